#pragma once
// Where a program finds the files it ships beside itself and loads or starts only when needed
// (the OpenImageIO plugin of image.h, the p3ds-texconv helper of image/texconv.h).
#include <filesystem>
#include <vector>

namespace p3ds {

// The folder of the running executable (/proc/self/exe resolved), or "" when it is unknown.
std::filesystem::path executableDir();

// The places to look for `file`, in order. When the environment variable `env_var` is set and
// not empty, its value is the only place. Else, beside the executable: `rel_dir`/file (the
// installed layout, when rel_dir is not null), ../lib/phong3ds/file, file in the executable's
// own folder (none of these when the executable's folder is unknown); then `build_dir`/file
// (the build tree, when build_dir is not null).
std::vector<std::filesystem::path> companionCandidates(const char* env_var, const char* file,
                                                       const char* rel_dir, const char* build_dir);

}  // namespace p3ds
