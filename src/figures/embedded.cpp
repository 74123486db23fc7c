// Lookup in the scene files compiled in by CMake (embedded_scenes.cpp).
#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "figures/catalog.h"

namespace p3ds::figures {
namespace detail {
extern const std::pair<std::string_view, std::string_view> kEmbeddedScenes[];
extern const unsigned kEmbeddedSceneCount;
}  // namespace detail

std::optional<std::string_view> embeddedScene(std::string_view relative_path) {
  for (unsigned i = 0; i < detail::kEmbeddedSceneCount; ++i)
    if (detail::kEmbeddedScenes[i].first == relative_path) return detail::kEmbeddedScenes[i].second;
  return std::nullopt;
}

std::vector<std::string> embeddedScenePaths() {
  std::vector<std::string> out;
  for (unsigned i = 0; i < detail::kEmbeddedSceneCount; ++i)
    out.emplace_back(detail::kEmbeddedScenes[i].first);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace p3ds::figures
