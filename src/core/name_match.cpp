// Why each rule: real .3ds files store upper-case 8.3 names next to mixed-case files, and names
// cut to 12 characters (docs/FORMAT_3DS.md, docs/GLTF.md §2).
#include "core/name_match.h"

namespace p3ds {
namespace {

char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

size_t extensionLength(std::string_view n) {
  const size_t dot = n.rfind('.');
  return dot == std::string_view::npos ? 0 : n.size() - dot - 1;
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

// Rule 4 of paths.h: `stored` was cut from `on_disk`.
bool matchCut(std::string_view stored, std::string_view on_disk) {
  if (on_disk.size() <= stored.size()) return false;
  // A name cut inside its extension keeps the dot ("crate-base.p", "STONE.TI").
  const bool shorter_ext =
      stored.find('.') != std::string_view::npos && extensionLength(stored) < extensionLength(on_disk);
  if (stored.size() != 12 && !shorter_ext) return false;
  return equalsNoCase(on_disk.substr(0, stored.size()), stored);
}

}  // namespace p3ds
