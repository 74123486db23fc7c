#include "cli/file_names.h"

#include <set>

namespace p3ds::cli {

std::string safeFileName(const std::string& name) {
  std::string s;
  for (char c : name) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    s += keep ? c : '_';
  }
  return s.empty() ? "unnamed" : s;
}

std::vector<std::string> distinctFileNames(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (const auto& n : names) {
    const std::string base = safeFileName(n);
    std::string name = base;
    for (int k = 2; used.count(name) != 0; ++k) name = base + "_" + std::to_string(k);
    used.insert(name);
    out.push_back(name);
  }
  return out;
}

}  // namespace p3ds::cli
