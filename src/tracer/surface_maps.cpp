// Texture maps at a hit (see surface_maps.h). The level of detail is log2 of the sample's
// footprint in texels (Williams 1983), the footprint estimated from the distance, the pixel's
// angle and the surface's UV density instead of ray differentials: cheap, and exact enough to
// choose a mip level.
#include "tracer/surface_maps.h"

#include <algorithm>
#include <cmath>

#include "core/paths.h"
#include "model/mapping.h"

namespace p3ds {

const MipTexture* TextureCache::get(const std::filesystem::path& path, std::string& error) {
  const std::string key = path.string();
  if (auto f = textures_.find(key); f != textures_.end()) return f->second.get();
  if (auto f = failures_.find(key); f != failures_.end()) {
    error = f->second;
    return nullptr;
  }
  ImageF img;
  std::string e = readImage(path, img);
  if (!e.empty()) {
    failures_[key] = e;
    error = e;
    return nullptr;
  }
  auto tex = std::make_unique<MipTexture>(std::move(img));
  const MipTexture* p = tex.get();
  textures_[key] = std::move(tex);
  return p;
}

namespace {

// textureLookupUv has already tiled the coordinate into [0,1]²; the filter then wraps across
// the seam for a repeating map and clamps for mirrored (continuous at the edge) and clamped ones.
TexWrap wrapFor(Tiling t) { return t == Tiling::Wrap ? TexWrap::Repeat : TexWrap::Clamp; }

BoundMap bind(const std::optional<TextureMap>& map, const char* channel,
              const std::vector<std::filesystem::path>& dirs, TextureCache& cache, Diagnostics& diag,
              const std::string& where) {
  BoundMap b;
  if (!map || map->file.empty()) return b;
  if (!(map->amount > 0.0f)) return b;  // amount 0: the map has no effect, never loaded
  TextureLookup look = resolveTexture(map->file, dirs);
  if (!look.path) {
    diag.warn(where + "/maps/" + channel, "texture \"" + map->file + "\" not used: " + look.message);
    return b;
  }
  // Found other than as written in the model's folder: say which file (the same as 3ds2gltf's).
  if (!look.message.empty()) diag.info(where + "/maps/" + channel, look.message);
  std::string err;
  b.texture = cache.get(*look.path, err);
  if (!b.texture) {
    diag.warn(where + "/maps/" + channel, "texture \"" + map->file + "\" not used: " + err);
    return b;
  }
  b.params = *map;
  b.wrap = wrapFor(map->tiling);
  const UvAffine A = uvAffine(*map);
  b.uv_scale = static_cast<float>(std::sqrt(std::abs(A.a * A.d - A.b * A.c)));
  return b;
}

// The texel at uv, or nullopt where a clamped map does not reach.
inline std::optional<glm::vec3> lookup(const BoundMap& b, glm::vec2 uv, float uv_footprint) {
  const std::optional<glm::vec2> t = textureLookupUv(b.params, uv);
  if (!t) return std::nullopt;
  const float texels =
      uv_footprint * b.uv_scale * static_cast<float>(std::max(b.texture->width(), b.texture->height()));
  // 3ds Max's texture blur widens the filter: blur 1 doubles the footprint (our choice).
  const float lod = texels > 0.0f ? std::log2(texels * (1.0f + b.params.blur)) : 0.0f;
  glm::vec3 c = b.texture->sample(*t, lod, b.wrap);
  if (b.params.invert) c = glm::vec3(1.0f) - c;
  return c;
}

}  // namespace

SurfaceMaps resolveSurfaceMaps(const Material& m, const std::vector<std::filesystem::path>& dirs,
                               TextureCache& cache, Diagnostics& diag, const std::string& where,
                               bool specular_lobe) {
  SurfaceMaps s;
  s.diffuse = bind(m.map(MapChannel::Diffuse), "diffuse", dirs, cache, diag, where);
  s.specular = bind(m.map(MapChannel::Specular), "specular", dirs, cache, diag, where);
  s.level = bind(m.map(MapChannel::SpecularLevel), "specular_level", dirs, cache, diag, where);
  s.opacity = bind(m.map(MapChannel::Opacity), "opacity", dirs, cache, diag, where);
  // Mono self-illumination only: in colour mode the map would stand for the colour, which the
  // shading law takes from the material (model/shading.h).
  if (!m.self_illum_color)
    s.self_illum = bind(m.map(MapChannel::SelfIllum), "self_illum", dirs, cache, diag, where);
  // Under an exponent override the glossiness does not set n, so neither does its map.
  if (specular_lobe && !m.exponent_override)
    s.glossiness = bind(m.map(MapChannel::Glossiness), "glossiness", dirs, cache, diag, where);
  std::string ignored;
  if (m.exponent_override && m.map(MapChannel::Glossiness) && !m.map(MapChannel::Glossiness)->file.empty())
    ignored += "glossiness (exponent override)";
  for (MapChannel c : {MapChannel::Bump, MapChannel::Reflection, MapChannel::Texture2})
    if (m.map(c) && !m.map(c)->file.empty())
      ignored += (ignored.empty() ? "" : ", ") + std::string(mapChannelName(c));
  if (m.self_illum_color && m.map(MapChannel::SelfIllum) && !m.map(MapChannel::SelfIllum)->file.empty())
    ignored += (ignored.empty() ? "" : ", ") + std::string("self_illum (colour mode)");
  if (!ignored.empty()) diag.warn(where + "/maps", "not rendered by the previewer: " + ignored);
  return s;
}

unsigned applySurfaceMaps(const SurfaceMaps& maps, glm::vec2 uv, float uv_footprint, HitColors& hc) {
  unsigned n = 0;
  if (maps.diffuse) {
    if (auto c = lookup(maps.diffuse, uv, uv_footprint))
      hc.diffuse = blendColorMap(hc.diffuse, *c, maps.diffuse.params.amount);
    ++n;
  }
  if (maps.specular) {
    if (auto c = lookup(maps.specular, uv, uv_footprint))
      hc.specular = blendColorMap(hc.specular, *c, maps.specular.params.amount);
    ++n;
  }
  if (maps.level) {
    if (auto c = lookup(maps.level, uv, uv_footprint))
      hc.level = modulateLevel(hc.level, monoOf(*c), maps.level.params.amount);
    ++n;
  }
  if (maps.opacity) {
    if (auto c = lookup(maps.opacity, uv, uv_footprint))
      hc.opacity = blendScalarMap(hc.opacity, monoOf(*c), maps.opacity.params.amount);
    ++n;
  }
  if (maps.self_illum) {
    if (auto c = lookup(maps.self_illum, uv, uv_footprint))
      hc.self_illum = blendScalarMap(hc.self_illum, monoOf(*c), maps.self_illum.params.amount);
    ++n;
  }
  return n;
}

std::optional<float> glossinessAt(const SurfaceMaps& maps, glm::vec2 uv, float uv_footprint, float base) {
  if (!maps.glossiness) return std::nullopt;
  const std::optional<glm::vec3> c = lookup(maps.glossiness, uv, uv_footprint);
  if (!c) return std::nullopt;
  return blendScalarMap(base, monoOf(*c), maps.glossiness.params.amount);
}

}  // namespace p3ds
