// Texture-map helpers: texel combination (docs/MODEL.md §5.1) and the UV transform in 3ds Max's
// convention (docs/MODEL.md §6; tests/model/uv_reference_test.cpp checks it against the
// reference renders of the UVTransformTest files).
#include "model/mapping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace p3ds {

// ---- texel combination -----------------------------------------------------------------------

glm::vec3 blendColorMap(glm::vec3 base, glm::vec3 texel, float amount) {
  const float a = std::isfinite(amount) ? std::clamp(amount, 0.0f, 1.0f) : 1.0f;
  return base + (texel - base) * a;
}

float blendScalarMap(float base, float texel_mono, float amount) {
  const float a = std::isfinite(amount) ? std::clamp(amount, 0.0f, 1.0f) : 1.0f;
  return base + (texel_mono - base) * a;
}

float modulateLevel(float level, float texel_mono, float amount) {
  const float a = std::isfinite(amount) ? std::clamp(amount, 0.0f, 1.0f) : 1.0f;
  return level * ((1.0f - a) + a * texel_mono);
}

float monoOf(glm::vec3 t) { return (t.x + t.y + t.z) / 3.0f; }

// ---- UV transform ------------------------------------------------------------------------------

UvAffine uvAffine(const TextureMap& map) {
  // t = S·Rot(W)·(uv − c − O) + c, then ×2 about the origin for mirror.
  const double W = static_cast<double>(map.uv_rotation_deg) * std::numbers::pi / 180.0;
  const double cw = std::cos(W), sw = std::sin(W);
  const double su = static_cast<double>(map.uv_scale.x), sv = static_cast<double>(map.uv_scale.y);
  const double k = map.tiling == Tiling::Mirror ? 2.0 : 1.0;
  UvAffine m;
  m.a = k * su * cw;
  m.b = -k * su * sw;
  m.c = k * sv * sw;
  m.d = k * sv * cw;
  const double px = 0.5 + static_cast<double>(map.uv_offset.x),
               py = 0.5 + static_cast<double>(map.uv_offset.y);
  m.tx = -(m.a * px + m.b * py) + k * 0.5;
  m.ty = -(m.c * px + m.d * py) + k * 0.5;
  return m;
}

glm::vec2 applyUvTransform(const TextureMap& map, glm::vec2 uv) {
  const glm::dvec2 t = uvAffine(map).apply(glm::dvec2(uv));
  return {static_cast<float>(t.x), static_cast<float>(t.y)};
}

std::optional<glm::vec2> wrapUv(Tiling tiling, glm::vec2 t) {
  if (!std::isfinite(t.x) || !std::isfinite(t.y)) return std::nullopt;
  switch (tiling) {
    case Tiling::Wrap:
      return glm::vec2(t.x - std::floor(t.x), t.y - std::floor(t.y));
    case Tiling::Mirror: {
      auto tri = [](float x) {
        const float m = x - 2.0f * std::floor(x * 0.5f);  // [0, 2)
        return m <= 1.0f ? m : 2.0f - m;
      };
      return glm::vec2(tri(t.x), tri(t.y));
    }
    case Tiling::Clamp:
      if (t.x < 0.0f || t.x > 1.0f || t.y < 0.0f || t.y > 1.0f) return std::nullopt;
      return t;
  }
  return std::nullopt;
}

std::optional<glm::vec2> textureLookupUv(const TextureMap& map, glm::vec2 uv_3ds) {
  return wrapUv(map.tiling, applyUvTransform(map, uv_3ds));
}

}  // namespace p3ds
