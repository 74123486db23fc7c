#pragma once
// Texture maps on a surface: resolving a material's maps to loaded, mip-mapped textures once
// per render, and applying them at a hit.
//
// Channels used by the previewer: diffuse and specular (colour: base → texel by amount),
// specular_level (the texel's mean of R, G, B, blended 1 → texel by amount, multiplies the
// level: 3ds Max's importer reads the shininess map this way, SPEC §3) and opacity (the texel's
// mean, blended 1 → texel by amount, multiplies the opacity). Bump, reflection, self-illum,
// glossiness and texture2 maps are not rendered (one warning per material). A map whose file
// cannot be found or read is dropped with a warning naming it.
// UVs go through the map's transform (uvTransform below) and its tiling mode.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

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

 private:
  std::map<std::string, std::unique_ptr<MipTexture>> textures_;
  std::map<std::string, std::string> failures_;
};

struct BoundMap {
  const MipTexture* texture = nullptr;
  TextureMap params;
  TexWrap wrap = TexWrap::Repeat;
  explicit operator bool() const { return texture != nullptr; }
};

struct SurfaceMaps {
  BoundMap diffuse, specular, level, opacity;
  bool empty() const { return !diffuse && !specular && !level && !opacity; }
};

// The map's UV transform: rotation by uv_rotation_deg about the map's centre (0.5, 0.5), then
// uv_scale about the centre, then uv_offset: uv' = R·(uv − ½)·scale + ½ + offset
// (3ds Max's StdUVGen: tiling repeats the map `scale` times, offset moves it, angle turns it).
glm::vec2 uvTransform(const TextureMap& map, glm::vec2 uv);

SurfaceMaps resolveSurfaceMaps(const Material& m, const std::vector<std::filesystem::path>& dirs, TextureCache& cache,
                               Diagnostics& diag, const std::string& where);

// Applies the maps at uv; uv_footprint is the sample's footprint in UV units (before the map's
// scale). Returns the number of texture lookups.
unsigned applySurfaceMaps(const SurfaceMaps& maps, glm::vec2 uv, float uv_footprint, HitColors& hc);

}  // namespace p3ds
