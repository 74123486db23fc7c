// Texture lookup (see paths.h): the refusals, the folders of each step, the choice between
// candidates. The name rules are name_match.h's, the image test image_sniff.h's. Why the steps:
// asset trees keep their images in a folder beside the models (docs/GLTF.md §2); the refusals
// keep a hostile file from reading outside the folders the user allowed.
#include "core/paths.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <system_error>

namespace fs = std::filesystem;

namespace p3ds {
namespace {

bool isRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

struct Entry {
  std::string name;
  bool dir = false;  // a real folder (never a symbolic link to one)
};

// The entries of dir ("." and ".." left out), sorted (byte order) so that choices are
// deterministic. readdir rather than std::filesystem::directory_iterator: the iterator builds
// and splits a path per entry (measured: most of a small conversion's lookup cost). d_type says
// which entries are folders; lstat only where the file system does not.
std::vector<Entry> listDir(const std::string& dir) {
  std::vector<Entry> entries;
  DIR* d = ::opendir(dir.empty() ? "." : dir.c_str());
  if (!d) return entries;
  while (const dirent* e = ::readdir(d)) {
    const char* n = e->d_name;
    if (n[0] == '.' && (n[1] == '\0' || (n[1] == '.' && n[2] == '\0'))) continue;
    Entry x;
    x.name = n;
    if (e->d_type == DT_DIR) {
      x.dir = true;
    } else if (e->d_type == DT_UNKNOWN) {
      struct stat st {};
      const std::string p = dir.empty() ? x.name : dir + "/" + x.name;
      x.dir = ::lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
    }
    entries.push_back(std::move(x));
  }
  ::closedir(d);
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.name < b.name; });
  return entries;
}

// The listings one resolveTexture call has made (each folder is read once per call; not across
// calls: a folder may change between conversions of a tree).
class DirCache {
 public:
  const std::vector<Entry>& entries(const fs::path& dir) {
    for (const auto& [d, n] : dirs_)
      if (d == dir.native()) return n;
    dirs_.emplace_back(dir.native(), listDir(dir.native()));
    return dirs_.back().second;
  }

 private:
  std::vector<std::pair<std::string, std::vector<Entry>>> dirs_;
};

bool inside(const fs::path& file, const fs::path& folder) {
  std::error_code ec1, ec2;
  fs::path f = fs::weakly_canonical(file, ec1);
  fs::path d = fs::weakly_canonical(folder.empty() ? fs::path(".") : folder, ec2);
  if (ec1 || ec2) return false;
  auto [dit, fit] = std::mismatch(d.begin(), d.end(), f.begin(), f.end());
  // d may end with an empty component when it had a trailing separator.
  return dit == d.end() || (std::next(dit) == d.end() && dit->empty());
}

std::string joined(const std::string& base, const std::vector<std::string>& names) {
  std::string q = base;
  for (const std::string& n : names) {
    if (!q.empty() && q.back() != '/') q.push_back('/');
    q += n;
  }
  return q;
}

// What `root / names...` (names: on-disk names, none "." or "..") is, found with one lstat per
// name instead of canonicalising both paths (a readlink per component of each, ~20 system
// calls): when no name is a symbolic link, the canonical path of the file is the canonical root
// followed by the names, so it is inside the root, and lstat's type is stat's.
enum class Found { Missing, NotRegular, Regular, Symlink };
Found lookThrough(const fs::path& root, const std::vector<std::string>& names) {
  std::string q = root.native();
  struct stat st {};
  for (const std::string& n : names) {
    if (!q.empty() && q.back() != '/') q.push_back('/');
    q += n;
    if (::lstat(q.c_str(), &st) != 0) return Found::Missing;
    if (S_ISLNK(st.st_mode)) return Found::Symlink;
  }
  return S_ISREG(st.st_mode) ? Found::Regular : Found::NotRegular;
}

// One folder a step searches: `root / rel...`, `distance` steps from the model's folder.
struct Place {
  fs::path root;
  std::vector<std::string> rel;
  int distance = 0;
  fs::path dir() const { return joined(root.native(), rel); }
};

// Adds the subfolders of `root / rel` down to `depth` more levels (never through a symbolic
// link; depth < 0: no limit), each `distance + its depth` away.
void addSubfolders(DirCache& cache, const fs::path& root, const std::vector<std::string>& rel, int depth,
                   int distance, std::vector<Place>& out) {
  if (depth == 0) return;
  for (const Entry& e : cache.entries(joined(root.native(), rel))) {
    if (!e.dir) continue;
    std::vector<std::string> sub = rel;
    sub.push_back(e.name);
    out.push_back({root, sub, distance + 1});
    addSubfolders(cache, root, sub, depth < 0 ? -1 : depth - 1, distance + 1, out);
  }
}

struct Candidate {
  fs::path path;
  Place place;
  int rule = 0;
  uintmax_t bytes = 0;
  std::string format;
};

class Resolver {
 public:
  Resolver(std::string_view name, std::vector<std::string> comps) : name_(name), comps_(std::move(comps)) {}

  // The first image `place` holds under the name (paths.h rules 1–4), if any.
  std::optional<Candidate> findIn(const Place& place) {
    // Rule 1 without listing the folder: one lstat per component.
    {
      std::vector<std::string> names = place.rel;
      names.insert(names.end(), comps_.begin(), comps_.end());
      if (auto c = accept(place, names, 1)) return c;
    }
    // The folder components, case-insensitively (the first in byte order).
    std::vector<std::string> names = place.rel;
    for (size_t i = 0; i + 1 < comps_.size(); ++i) {
      const std::vector<Entry>& entries = cache_.entries(joined(place.root.native(), names));
      auto it = std::find_if(entries.begin(), entries.end(),
                             [&](const Entry& e) { return equalsNoCase(e.name, comps_[i]); });
      if (it == entries.end()) return std::nullopt;
      names.push_back(it->name);
    }
    const std::string& last = comps_.back();
    const std::vector<Entry>& entries = cache_.entries(joined(place.root.native(), names));
    names.push_back({});
    auto tryRule = [&](int rule, auto pred) -> std::optional<Candidate> {
      for (const Entry& e : entries) {
        if (e.dir || !pred(e.name)) continue;
        names.back() = e.name;
        if (auto c = accept(place, names, rule)) return c;
      }
      return std::nullopt;
    };
    if (auto c = tryRule(2, [&](const std::string& n) { return equalsNoCase(n, last); })) return c;
    if (auto c = tryRule(3, [&](const std::string& n) { return match83(last, n); })) return c;
    // Rule 4 needs exactly one image.
    std::optional<Candidate> cut;
    int images = 0;
    for (const Entry& e : entries) {
      if (e.dir || !matchCut(last, e.name)) continue;
      names.back() = e.name;
      if (auto c = accept(place, names, 4)) {
        if (++images == 1) cut = std::move(c);
      }
    }
    if (images > 1) {
      ambiguous_ = "'" + last + "' is the start of " + std::to_string(images) + " images' names in " +
                   place.dir().string();
      return std::nullopt;
    }
    return cut;
  }

  std::string refusal_, not_image_, ambiguous_;

 private:
  std::optional<Candidate> accept(const Place& place, const std::vector<std::string>& names, int rule) {
    const Found found = lookThrough(place.root, names);
    if (found == Found::Missing || found == Found::NotRegular) return std::nullopt;
    const fs::path p = joined(place.root.native(), names);
    // A symbolic link on the way: where it leads decides (stat follows it, then both paths are
    // canonicalised).
    if (found == Found::Symlink) {
      if (!isRegularFile(p)) return std::nullopt;
      if (!inside(p, place.root)) {
        if (refusal_.empty())
          refusal_ = "texture '" + name_ + "' resolves outside its folder (symbolic link at " + p.string() +
                     "); refused";
        return std::nullopt;
      }
    }
    std::string format = sniffImage(p);
    if (format.empty()) {
      if (not_image_.empty()) not_image_ = p.string();
      return std::nullopt;
    }
    Candidate c;
    c.path = p;
    c.place = place;
    c.rule = rule;
    c.format = std::move(format);
    std::error_code ec;
    c.bytes = fs::file_size(p, ec);
    return c;
  }

  std::string name_;
  std::vector<std::string> comps_;
  DirCache cache_;

 public:
  DirCache& cache() { return cache_; }
};

// Steps of paths.h between a folder of the tree and the model's folder (both relative to the
// tree's root, component by component).
int treeDistance(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  size_t common = 0;
  while (common < a.size() && common < b.size() && a[common] == b[common]) ++common;
  return static_cast<int>(a.size() - common + b.size() - common);
}

bool conventionalTextureFolder(std::string_view n) {
  for (const char* c : {"textures", "texture", "maps", "images", "bitmaps", "tex"})
    if (equalsNoCase(n, c)) return true;
  return false;
}

std::string describe(std::string_view name, const Candidate& c, size_t candidates, bool plain_folder) {
  static const char* how[] = {"", "", "matched case-insensitively", "matched by its 8.3 name",
                              "matched as a cut name"};
  std::string m = "texture '" + std::string(name) + "' ";
  m += plain_folder ? "found as '" + c.path.filename().string() + "'" : "found as '" + c.path.string() + "'";
  std::string notes = how[c.rule];
  if (candidates > 1) {
    if (!notes.empty()) notes += "; ";
    notes += "chosen from " + std::to_string(candidates) +
             " candidates: the nearest folder, then the largest image";
  }
  if (!notes.empty()) m += " (" + notes + ")";
  return m;
}

}  // namespace

TextureLookup findTexture(std::string_view name, const TextureSearch& search) {
  TextureLookup r;
  auto refuse = [&](std::string why) {
    r.refused = true;
    r.message = "texture name '" + std::string(name.substr(0, name.find('\0'))) + "' refused: " + why;
    return r;
  };
  if (name.empty()) return refuse("empty name");
  if (name.find('\0') != std::string_view::npos) return refuse("contains a NUL byte");
  if (name.front() == '/' || name.front() == '\\') return refuse("absolute path");
  if (name.size() >= 2 && name[1] == ':' &&
      ((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= 'a' && name[0] <= 'z')))
    return refuse("drive letter");
  std::vector<std::string> comps = splitComponents(name);
  if (comps.empty()) return refuse("no file name");
  for (const std::string& c : comps)
    if (c == "..") return refuse("'..' would leave the allowed folders");

  Resolver res(name, comps);
  const fs::path model = search.model_dir.empty() ? fs::path(".") : search.model_dir;

  // Searches the places of one step; true when it found (and chose) an image.
  auto step = [&](const std::vector<Place>& places, bool first_step) {
    std::vector<Candidate> found;
    for (const Place& p : places)
      if (auto c = res.findIn(p)) found.push_back(std::move(*c));
    if (found.empty()) return false;
    auto best = std::min_element(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
      if (a.place.distance != b.place.distance) return a.place.distance < b.place.distance;
      if (a.bytes != b.bytes) return a.bytes > b.bytes;
      return a.path.native() < b.path.native();
    });
    r.path = best->path;
    r.format = best->format;
    if (!first_step || best->rule != 1) r.message = describe(name, *best, found.size(), first_step);
    return true;
  };

  // (a) the model's folder.
  if (step({Place{model, {}, 0}}, true)) return r;
  // (b) its subfolders.
  {
    std::vector<Place> places;
    addSubfolders(res.cache(), model, {}, 2, 0, places);
    if (!places.empty() && step(places, false)) return r;
  }
  // (c) the conventional texture folders beside it.
  {
    const fs::path parent = model / "..";
    std::vector<Place> places;
    for (const Entry& e : res.cache().entries(parent)) {
      if (!e.dir || !conventionalTextureFolder(e.name)) continue;
      const fs::path root = parent / e.name;
      places.push_back({root, {}, 2});
      addSubfolders(res.cache(), root, {}, 2, 2, places);
    }
    if (!places.empty() && step(places, false)) return r;
  }
  // (d) the whole tree, then each extra folder.
  if (!search.tree_root.empty()) {
    std::error_code ec;
    const fs::path rel = fs::relative(model, search.tree_root, ec);
    std::vector<std::string> model_rel;
    if (!ec)
      for (const fs::path& c : rel)
        if (c != ".") model_rel.push_back(c.string());
    std::vector<Place> places = {Place{search.tree_root, {}, 0}};
    addSubfolders(res.cache(), search.tree_root, {}, -1, 0, places);
    for (Place& p : places) p.distance = treeDistance(p.rel, model_rel);
    if (step(places, false)) return r;
  }
  for (const fs::path& extra : search.extra_dirs) {
    std::vector<Place> places = {Place{extra, {}, 0}};
    addSubfolders(res.cache(), extra, {}, 2, 0, places);
    if (step(places, false)) return r;
  }

  if (!res.refusal_.empty()) {
    r.refused = true;
    r.message = res.refusal_;
  } else {
    r.message = "texture '" + std::string(name) + "' not found";
    if (!res.ambiguous_.empty()) r.message += " (" + res.ambiguous_ + ")";
    if (!res.not_image_.empty()) r.message += " (" + res.not_image_ + " is not an image)";
  }
  return r;
}

TextureLookup resolveTexture(std::string_view name, const std::vector<fs::path>& folders) {
  if (folders.empty()) {
    TextureLookup r;
    r.message =
        "texture '" + std::string(name.substr(0, name.find('\0'))) + "' not found (no folder to look in)";
    return r;
  }
  TextureSearch s;
  if (!folders.empty()) s.model_dir = folders.front();
  for (size_t i = 1; i < folders.size(); ++i) s.extra_dirs.push_back(folders[i]);
  return findTexture(name, s);
}

}  // namespace p3ds
