#include "core/companion.h"

#include <cstdlib>
#include <system_error>

namespace p3ds {

std::filesystem::path executableDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

std::vector<std::filesystem::path> companionCandidates(const char* env_var, const char* file,
                                                       const char* rel_dir, const char* build_dir) {
  std::vector<std::filesystem::path> out;
  const char* env = std::getenv(env_var);
  if (env && *env) {
    out.emplace_back(env);
    return out;
  }
  const std::filesystem::path dir = executableDir();
  if (!dir.empty()) {
    if (rel_dir) out.push_back(dir / rel_dir / file);
    out.push_back(dir / "../lib/phong3ds" / file);
    out.push_back(dir / file);
  }
  if (build_dir) out.push_back(std::filesystem::path(build_dir) / file);
  return out;
}

}  // namespace p3ds
