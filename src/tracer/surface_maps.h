#pragma once
// Texture maps on a surface: resolving a material's maps to loaded, mip-mapped textures once
// per render, and applying them at a hit.
//
// Channels used by the previewer, combined as model/mapping.h says: diffuse and specular
// (blendColorMap), specular_level (modulateLevel with the texel's monoOf: docs/MODEL.md §5.1,
// the shininess map modulates the level), opacity and mono self-illumination (blendScalarMap), and
// glossiness (blendScalarMap; the caller turns it into the hit's exponent, docs/MODEL.md §5.1).
// Bump, reflection and texture2 maps, a self-illum map in colour mode and a glossiness map
// under an exponent override are not rendered (one warning per material). A map whose file
// cannot be found or read is dropped with a warning naming it.
// UVs go through the map's transform and tiling (model/mapping.h textureLookupUv); a Clamp map
// outside [0,1]² leaves the base value. Filtering: bilinear + mip-maps, the level of detail
// from the sample's footprint scaled by the transform's |det A|^½.
#include <filesystem>
#include <glm/vec2.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/diag.h"
#include "image/texture.h"
#include "model/material.h"
#include "model/shading.h"

namespace p3ds {

// Loaded textures by resolved path (one load per file per render).
class TextureCache {
 public:
  // nullptr (and a reason in `error`) when the file cannot be read.
  const MipTexture* get(const std::filesystem::path& path, std::string& error);
  size_t size() const { return textures_.size(); }
  // The resolved paths of every texture loaded (outputs must never replace one of them).
  std::vector<std::filesystem::path> paths() const {
    std::vector<std::filesystem::path> out;
    for (const auto& [path, tex] : textures_) out.emplace_back(path);
    return out;
  }

 private:
  std::map<std::string, std::unique_ptr<MipTexture>> textures_;
  std::map<std::string, std::string> failures_;
};

struct BoundMap {
  const MipTexture* texture = nullptr;
  TextureMap params;
  TexWrap wrap = TexWrap::Repeat;  // filter wrap at the edges of [0,1]² after textureLookupUv
  float uv_scale = 1.0f;           // |det A|^½ of the map's UV transform
  explicit operator bool() const { return texture != nullptr; }
};

struct SurfaceMaps {
  BoundMap diffuse, specular, level, opacity, self_illum, glossiness;
  bool empty() const { return !diffuse && !specular && !level && !opacity && !self_illum && !glossiness; }
};

// `specular_lobe`: the material's specular term is computed at all (PreparedMaterial::path is
// not None); without it a glossiness map has no effect and is not loaded.
SurfaceMaps resolveSurfaceMaps(const Material& m, const std::vector<std::filesystem::path>& dirs,
                               TextureCache& cache, Diagnostics& diag, const std::string& where,
                               bool specular_lobe);

// Applies the maps at uv; uv_footprint is the sample's footprint in UV units (before the map's
// scale). Returns the number of texture lookups.
unsigned applySurfaceMaps(const SurfaceMaps& maps, glm::vec2 uv, float uv_footprint, HitColors& hc);

// The glossiness at uv: the material's `base` blended with the glossiness map's mono value by
// its amount; nullopt without a glossiness map or where a clamped one does not reach.
std::optional<float> glossinessAt(const SurfaceMaps& maps, glm::vec2 uv, float uv_footprint, float base);

}  // namespace p3ds
