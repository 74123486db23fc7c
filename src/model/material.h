#pragma once
// The canonical Phong material: one exact, documented model (docs/MODEL.md), read by the glTF
// writer and the tracer. Plain data with the defaults of a new 3ds Max Standard material
// (SDK Reset(), docs/MODEL.md §4), except shader = Phong. Colours are display-space
// (gamma-corrected, as 3ds Max of the paper's era shaded) values in [0,1].
#include <array>
#include <cmath>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

namespace p3ds {

// Specular lobe. Phong: c = R·V, n = 2^(10g). Blinn: c = N·H, n = 4·2^(10g).
enum class Shader { Phong, Blinn };

// The paper's k in S = Sl·Sm·max(k·(R·V),0)^n (docs/MODEL.md §1):
//  Soften       — 3ds Max: k = s(N·L/soften), s(r) = r(2−r), applied only where N·L < soften.
//  InsideConst  — the paper's literal formula: constant k inside the power.
//  OutsideConst — the textbook form: k·max(R·V,0)^n.
enum class KMode { Soften, InsideConst, OutsideConst };

// Map channels of extras.phong.maps (docs/GLTF.md §3), in that order.
enum class MapChannel {
  Diffuse,
  Specular,
  SpecularLevel,
  Glossiness,
  Opacity,
  Bump,
  SelfIllum,
  Reflection,
  Texture2
};
inline constexpr size_t kMapChannelCount = 9;
const char* mapChannelName(MapChannel c);  // "diffuse", "specular", "specular_level", ...

// How UVs outside [0,1) are treated. From MAT_MAP_TILING: mirror bit → Mirror; no-wrap or decal
// → Clamp (3ds "decal" has no exact documented compositing: we treat it as no repeat); else Wrap.
enum class Tiling { Wrap, Mirror, Clamp };

struct TextureMap {
  std::string file;              // as named in the file (resolution against folders happens later)
  float amount = 1.0f;           // [0,1]: colour maps blend base → texel by amount
  glm::vec2 uv_scale{1.0f};      // MAT_MAP_USCALE / VSCALE (0 in a file becomes 1, warned)
  glm::vec2 uv_offset{0.0f};     // MAT_MAP_UOFFSET / VOFFSET
  float uv_rotation_deg = 0.0f;  // MAT_MAP_ANG, degrees
  Tiling tiling = Tiling::Wrap;
  float blur = 0.0f;          // MAT_MAP_TEXBLUR fraction
  bool invert = false;        // TEX_INVERT
  bool alpha_source = false;  // TEX_ALPHA_SOURCE
};

// A glTF 2.0 metallic-roughness material with KHR_materials_specular and KHR_materials_ior, as a
// glTF file stores it (linear RGB factors; docs/MODEL.md §15). A Material that carries one is
// shaded with the glTF BRDF (model/gltf_brdf.h) by the tracer; its Phong fields then only name
// and place it (two_sided, the base colour texture in maps[Diffuse]).
struct GltfPbr {
  glm::vec3 base_color{1.0f};      // baseColorFactor RGB, linear
  float alpha = 1.0f;              // baseColorFactor A
  bool blend = false;              // alphaMode BLEND: alpha is the opacity (OPAQUE and MASK: opaque)
  float metallic = 1.0f;           // metallicFactor [0,1]
  float roughness = 1.0f;          // roughnessFactor [0,1]; the distribution's alpha is roughness²
  float ior = 1.5f;                // KHR_materials_ior (≥ 1, or 0: F0 = 1)
  float specular = 1.0f;           // KHR_materials_specular specularFactor [0,1]
  glm::vec3 specular_color{1.0f};  // KHR_materials_specular specularColorFactor, linear, ≥ 0
  glm::vec3 emissive{0.0f};        // emissiveFactor, linear
  // maps[Diffuse] of the Material holds baseColorTexture (an sRGB texel times base_color).
};

struct Material {
  std::string name;                        // MAT_NAME
  Shader shader = Shader::Phong;           // see MAT_SHADING in import/material.cpp
  glm::vec3 ambient{150.0f / 255.0f};      // display RGB [0,1]; 3ds Max default 0.588 grey
  glm::vec3 diffuse{150.0f / 255.0f};      // display RGB [0,1]; default 0.588 grey
  glm::vec3 specular{229.0f / 255.0f};     // display RGB [0,1]; default 0.9 grey
  float specular_level = 0.0f;             // fraction [0, 9.99] (UI %/100), linear outside the power
  float glossiness = 0.1f;                 // fraction [0, 1] (UI/100); n = 2^(10g) (Phong)
  std::optional<float> exponent_override;  // n >= 1 directly (figure 2, tests); unset = from glossiness
  float soften = 0.1f;                     // [0, 1]
  KMode k_mode = KMode::Soften;
  float k = 1.0f;                             // constant k for InsideConst / OutsideConst
  float self_illum = 0.0f;                    // mono self-illumination [0, 1]
  std::optional<glm::vec3> self_illum_color;  // colour mode self-illumination (display RGB)
  float opacity = 1.0f;                       // [0, 1]; does not dim the highlight
  bool two_sided = false;                     // MAT_TWO_SIDE
  bool faceted = false;                       // MAT_SHADING flat: face normals
  bool wire = false;                          // MAT_WIRE (kept; rendered solid)
  std::array<std::optional<TextureMap>, kMapChannelCount> maps;
  std::optional<GltfPbr> gltf;  // set: the tracer shades this material with the glTF BRDF

  const std::optional<TextureMap>& map(MapChannel c) const { return maps[static_cast<size_t>(c)]; }
  std::optional<TextureMap>& map(MapChannel c) { return maps[static_cast<size_t>(c)]; }
};

}  // namespace p3ds
