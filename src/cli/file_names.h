#pragma once
// Names from an input (material names of a .3ds) as file names of outputs: `phong3ds swatch`'s
// OUT_<material>.png, `phong3ds compare`'s DIR/<material>.*.png.
#include <string>
#include <vector>

namespace p3ds::cli {

// Every byte other than an ASCII letter, digit, '-' or '_' becomes '_' (so no '/', '.', space
// or control character reaches a path); "" becomes "unnamed".
std::string safeFileName(const std::string& name);

// safeFileName of each name, made distinct in order: a result already given gets "_2", "_3", …
// (the first count that gives an unused name).
std::vector<std::string> distinctFileNames(const std::vector<std::string>& names);

}  // namespace p3ds::cli
