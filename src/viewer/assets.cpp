// Lookup in the assets compiled in by embed_assets.cmake (viewer_assets.cpp).
#include <string_view>
#include <utility>

#include "viewer/viewer.h"

namespace p3ds::viewer {
namespace detail {
extern const std::pair<std::string_view, std::string_view> kAssets[];
extern const unsigned kAssetCount;
}  // namespace detail

std::optional<std::string_view> asset(std::string_view name) {
  for (unsigned i = 0; i < detail::kAssetCount; ++i)
    if (detail::kAssets[i].first == name) return detail::kAssets[i].second;
  return std::nullopt;
}

}  // namespace p3ds::viewer
