// Texture maps at a hit (see surface_maps.h). The level of detail is log2 of the sample's
// footprint in texels (Williams 1983), the footprint estimated from the distance, the pixel's
// angle and the surface's UV density instead of ray differentials: cheap, and exact enough to
// choose a mip level.
#include "tracer/surface_maps.h"

#include <algorithm>
#include <cmath>

#include "core/paths.h"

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

glm::vec2 uvTransform(const TextureMap& map, glm::vec2 uv) {
  glm::vec2 p = uv - glm::vec2(0.5f);
  if (map.uv_rotation_deg != 0.0f) {
    const float a = map.uv_rotation_deg * (3.14159265358979323846f / 180.0f);
    const float c = std::cos(a), s = std::sin(a);
    p = glm::vec2(c * p.x - s * p.y, s * p.x + c * p.y);
  }
  return p * map.uv_scale + glm::vec2(0.5f) + map.uv_offset;
}

namespace {

TexWrap wrapFor(Tiling t) {
  switch (t) {
    case Tiling::Mirror: return TexWrap::Mirror;
    case Tiling::Clamp: return TexWrap::Clamp;
    case Tiling::Wrap:
    default: return TexWrap::Repeat;
  }
}

BoundMap bind(const std::optional<TextureMap>& map, const char* channel, const std::vector<std::filesystem::path>& dirs,
              TextureCache& cache, Diagnostics& diag, const std::string& where) {
  BoundMap b;
  if (!map || map->file.empty()) return b;
  if (!(map->amount > 0.0f)) return b;  // amount 0: the map has no effect, never loaded
  TextureLookup look = resolveTexture(map->file, dirs);
  if (!look.path) {
    diag.warn(where + "/maps/" + channel, "texture \"" + map->file + "\" not used: " + look.message);
    return b;
  }
  std::string err;
  b.texture = cache.get(*look.path, err);
  if (!b.texture) {
    diag.warn(where + "/maps/" + channel, "texture \"" + map->file + "\" not used: " + err);
    return b;
  }
  b.params = *map;
  b.wrap = wrapFor(map->tiling);
  return b;
}

inline glm::vec3 lookup(const BoundMap& b, glm::vec2 uv, float uv_footprint) {
  const glm::vec2 t = uvTransform(b.params, uv);
  const float scale = std::max(std::abs(b.params.uv_scale.x), std::abs(b.params.uv_scale.y));
  const float texels = uv_footprint * scale * static_cast<float>(std::max(b.texture->width(), b.texture->height()));
  // 3ds Max's texture blur widens the filter: blur 1 doubles the footprint (our choice).
  const float lod = texels > 0.0f ? std::log2(texels * (1.0f + b.params.blur)) : 0.0f;
  glm::vec3 c = b.texture->sample(t, lod, b.wrap);
  if (b.params.invert) c = glm::vec3(1.0f) - c;
  return c;
}

}  // namespace

SurfaceMaps resolveSurfaceMaps(const Material& m, const std::vector<std::filesystem::path>& dirs, TextureCache& cache,
                               Diagnostics& diag, const std::string& where) {
  SurfaceMaps s;
  s.diffuse = bind(m.map(MapChannel::Diffuse), "diffuse", dirs, cache, diag, where);
  s.specular = bind(m.map(MapChannel::Specular), "specular", dirs, cache, diag, where);
  s.level = bind(m.map(MapChannel::SpecularLevel), "specular_level", dirs, cache, diag, where);
  s.opacity = bind(m.map(MapChannel::Opacity), "opacity", dirs, cache, diag, where);
  std::string ignored;
  for (MapChannel c : {MapChannel::Glossiness, MapChannel::Bump, MapChannel::SelfIllum, MapChannel::Reflection,
                       MapChannel::Texture2})
    if (m.map(c) && !m.map(c)->file.empty()) ignored += (ignored.empty() ? "" : ", ") + std::string(mapChannelName(c));
  if (!ignored.empty()) diag.warn(where + "/maps", "not rendered by the previewer: " + ignored);
  return s;
}

unsigned applySurfaceMaps(const SurfaceMaps& maps, glm::vec2 uv, float uv_footprint, HitColors& hc) {
  unsigned n = 0;
  if (maps.diffuse) {
    const float a = std::clamp(maps.diffuse.params.amount, 0.0f, 1.0f);
    hc.diffuse = hc.diffuse * (1.0f - a) + lookup(maps.diffuse, uv, uv_footprint) * a;
    ++n;
  }
  if (maps.specular) {
    const float a = std::clamp(maps.specular.params.amount, 0.0f, 1.0f);
    hc.specular = hc.specular * (1.0f - a) + lookup(maps.specular, uv, uv_footprint) * a;
    ++n;
  }
  if (maps.level) {
    const float a = std::clamp(maps.level.params.amount, 0.0f, 1.0f);
    const glm::vec3 c = lookup(maps.level, uv, uv_footprint);
    hc.level *= (1.0f - a) + a * (c.x + c.y + c.z) / 3.0f;
    ++n;
  }
  if (maps.opacity) {
    const float a = std::clamp(maps.opacity.params.amount, 0.0f, 1.0f);
    const glm::vec3 c = lookup(maps.opacity, uv, uv_footprint);
    hc.opacity *= (1.0f - a) + a * (c.x + c.y + c.z) / 3.0f;
    ++n;
  }
  return n;
}

}  // namespace p3ds
