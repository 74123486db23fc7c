// Texture lookup (see paths.h). Why each rule: docs/FORMAT_3DS.md §5 lists the real cases (upper-case
// 8.3 names next to mixed-case files, truncated names); the refusals keep a hostile file from
// reading outside the folders the user allowed (docs/FORMAT_3DS.md §5).
#include "core/paths.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <system_error>

namespace fs = std::filesystem;

namespace p3ds {
namespace {

char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

// Splits on '/' and '\'; drops empty and "." components.
std::vector<std::string> splitComponents(std::string_view name) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : name) {
    if (c == '/' || c == '\\') {
      if (!cur.empty() && cur != ".") out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty() && cur != ".") out.push_back(cur);
  return out;
}

bool isRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Names of the entries of dir ("." and ".." left out), sorted (byte order) so that choices are
// deterministic. readdir rather than std::filesystem::directory_iterator: the iterator builds
// and splits a path per entry (measured: most of a small conversion's lookup cost).
std::vector<std::string> listDir(const fs::path& dir) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (!d) return names;
  while (const dirent* e = ::readdir(d)) {
    const char* n = e->d_name;
    if (n[0] == '.' && (n[1] == '\0' || (n[1] == '.' && n[2] == '\0'))) continue;
    names.emplace_back(n);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

// The listings one resolveTexture call has made: stages 2 and 3 look at the same folders, and
// stage 3 tries two predicates on each, so each folder is read once per call (not across calls:
// a folder may change between conversions of a tree).
class DirCache {
 public:
  const std::vector<std::string>& names(const fs::path& dir) {
    for (const auto& [d, n] : dirs_)
      if (d == dir.native()) return n;
    dirs_.emplace_back(dir.native(), listDir(dir));
    return dirs_.back().second;
  }

 private:
  std::vector<std::pair<std::string, std::vector<std::string>>> dirs_;
};

// Matches one component in dir by a predicate; returns the on-disk name.
template <class Pred>
std::optional<std::string> findIn(DirCache& cache, const fs::path& dir, Pred pred) {
  for (const std::string& n : cache.names(dir))
    if (pred(n)) return n;
  return std::nullopt;
}

bool match83(std::string_view wanted, std::string_view on_disk) {
  if (equalsNoCase(dosName83(on_disk), wanted)) return true;
  // Windows short name "BERETT~1.JPG": base prefix before '~' digits, extension as 8.3.
  size_t dot = wanted.rfind('.');
  std::string_view wbase = wanted.substr(0, dot);
  std::string_view wext = dot == std::string_view::npos ? std::string_view{} : wanted.substr(dot + 1);
  size_t tilde = wbase.find('~');
  if (tilde == std::string_view::npos || tilde == 0 || tilde + 1 >= wbase.size()) return false;
  for (size_t i = tilde + 1; i < wbase.size(); ++i)
    if (wbase[i] < '0' || wbase[i] > '9') return false;
  std::string disk83 = dosName83(on_disk);
  size_t ddot = disk83.rfind('.');
  std::string dext = ddot == std::string::npos ? std::string{} : disk83.substr(ddot + 1);
  if (!equalsNoCase(dext, wext)) return false;
  size_t ddot_full = on_disk.rfind('.');
  std::string_view dbase = on_disk.substr(0, ddot_full);
  std::string_view prefix = wbase.substr(0, tilde);
  return dbase.size() >= prefix.size() && equalsNoCase(dbase.substr(0, prefix.size()), prefix);
}

bool inside(const fs::path& file, const fs::path& folder) {
  std::error_code ec1, ec2;
  fs::path f = fs::weakly_canonical(file, ec1);
  fs::path d = fs::weakly_canonical(folder, ec2);
  if (ec1 || ec2) return false;
  auto [dit, fit] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
  // d may end with an empty component when it had a trailing separator.
  return dit == d.end() || (std::next(dit) == d.end() && dit->empty());
}

// What `folder / names...` (names: on-disk names, none "." or "..") is, found with one lstat
// per name instead of canonicalising both paths (a readlink per component of each, ~20 system
// calls): when no name is a symbolic link, the canonical path of the file is the canonical
// folder followed by the names, so it is inside the folder, and lstat's type is stat's.
enum class Found { Missing, NotRegular, Regular, Symlink };
Found lookThrough(const fs::path& folder, const std::vector<std::string>& names) {
  std::string q = folder.native();
  struct stat st {};
  for (const std::string& n : names) {
    if (!q.empty() && q.back() != '/') q.push_back('/');
    q += n;
    if (::lstat(q.c_str(), &st) != 0) return Found::Missing;
    if (S_ISLNK(st.st_mode)) return Found::Symlink;
  }
  return S_ISREG(st.st_mode) ? Found::Regular : Found::NotRegular;
}

}  // namespace

bool equalsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (upper(a[i]) != upper(b[i])) return false;
  return true;
}

std::string dosName83(std::string_view filename) {
  size_t dot = filename.rfind('.');
  std::string_view base = filename.substr(0, dot);
  std::string_view ext = dot == std::string_view::npos ? std::string_view{} : filename.substr(dot + 1);
  std::string out;
  for (char c : base) {
    if (c == ' ' || c == '.') continue;  // DOS drops these from the base
    if (out.size() == 8) break;
    out.push_back(upper(c));
  }
  if (!ext.empty()) {
    out.push_back('.');
    size_t n = 0;
    for (char c : ext) {
      if (c == ' ') continue;
      if (n++ == 3) break;
      out.push_back(upper(c));
    }
  }
  return out;
}

TextureLookup resolveTexture(std::string_view name, const std::vector<fs::path>& folders) {
  TextureLookup r;
  auto refuse = [&](std::string why) {
    r.refused = true;
    r.message = "texture name '" + std::string(name.substr(0, name.find('\0'))) + "' refused: " + why;
    return r;
  };
  if (name.empty()) return refuse("empty name");
  if (name.find('\0') != std::string_view::npos) return refuse("contains a NUL byte");
  if (name.front() == '/' || name.front() == '\\') return refuse("absolute path");
  if (name.size() >= 2 && name[1] == ':' && ((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= 'a' && name[0] <= 'z')))
    return refuse("drive letter");
  std::vector<std::string> comps = splitComponents(name);
  if (comps.empty()) return refuse("no file name");
  for (const std::string& c : comps)
    if (c == "..") return refuse("'..' would leave the allowed folders");

  // Stage 1: as written. Stage 2: case-insensitive per component. Stage 3: like 2, with the last
  // component also matched by its 8.3 form.
  DirCache cache;
  std::vector<std::string> used;  // the on-disk name of each component
  for (int stage = 1; stage <= 3; ++stage) {
    for (const fs::path& folder : folders) {
      fs::path p = folder;
      used.clear();
      bool ok = true;
      for (size_t i = 0; i < comps.size() && ok; ++i) {
        const std::string& c = comps[i];
        bool last = i + 1 == comps.size();
        if (stage == 1) {
          p /= c;
          used.push_back(c);
          continue;
        }
        auto hit = findIn(cache, p, [&](const std::string& n) { return equalsNoCase(n, c); });
        if (!hit && stage == 3 && last) hit = findIn(cache, p, [&](const std::string& n) { return match83(c, n); });
        if (!hit) ok = false;
        else {
          p /= *hit;
          used.push_back(*hit);
        }
      }
      if (!ok) continue;
      const Found found = lookThrough(folder, used);
      if (found == Found::Missing || found == Found::NotRegular) continue;
      // A symbolic link on the way: where it leads decides (stat follows it, then both paths
      // are canonicalised).
      if (found == Found::Symlink && !isRegularFile(p)) continue;
      if (found == Found::Symlink && !inside(p, folder)) {
        r.refused = true;
        r.message = "texture '" + std::string(name) + "' resolves outside its folder (symbolic link); refused";
        return r;
      }
      r.path = p;
      if (stage == 2) r.message = "texture '" + std::string(name) + "' matched case-insensitively as '" + p.filename().string() + "'";
      if (stage == 3) r.message = "texture '" + std::string(name) + "' matched by its 8.3 name as '" + p.filename().string() + "'";
      return r;
    }
  }
  r.message = "texture '" + std::string(name) + "' not found";
  return r;
}

}  // namespace p3ds
