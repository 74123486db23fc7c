// Canonical Material → glTF material: the PBR approximation, KHR_materials_specular, the exact
// Phong material in extras.phong, and one warning per lossy step. docs/GLTF.md §2–4 give each
// formula and its reason; in short, the formulas (--pbr formulas):
//  - baseColorFactor = sRGB→linear(diffuse) (glTF factors are linear, 3ds colours are display
//    values, docs/GLTF.md §2), × (1 − self_illum) as 3ds Max dims diffuse; alpha = opacity.
//  - roughness = sqrt(α), α = sqrt(2/(n_B + 2)) — the Blinn–Phong ↔ Beckmann equivalence
//    (Walter et al. 2007, "Microfacet models for refraction", §5.2), n_B = 4·n for Phong
//    (a Phong lobe of exponent n ≈ a Blinn lobe of 4n) and n for Blinn; r = sqrt(α) because
//    glTF's roughness is perceptual (α = r²).
//  - KHR_materials_specular: specularColorFactor = linear(specular), specularFactor =
//    min(specular_level, 1): an approximation (Phong's level is a lobe height, not an F0).
//  - emissive: mono self-illum si → si · linear(diffuse); colour mode → linear(colour).
// The fitted factors (--pbr fitted, the default; docs/GLTF.md §2.1) start from these and replace
// roughness and the two specular factors, and scale the base colour, by the table that
// minimises the CIEDE2000 difference between the Phong swatch and the glTF BRDF's
// (gltf/pbr_fit.h, interpolated from the checked-in gltf/pbr_fit_table.inc).
#include <algorithm>
#include <cmath>

#include "core/srgb.h"
#include "gltf/builder.h"
#include "gltf/pbr_fit.h"
#include "model/shading.h"
#include "schema/phong_json.h"

using nlohmann::json;

namespace p3ds {

double srgbToLinear(double c) { return c >= 1.0 ? 1.0 : srgbDecode(c); }

double roughnessFromBlinnExponent(double n_B) {
  if (!(n_B > 0.0) || !std::isfinite(n_B)) return 1.0;
  double alpha = std::sqrt(2.0 / (n_B + 2.0));
  return std::clamp(std::sqrt(alpha), 0.0, 1.0);
}

namespace {

float lin(float c) { return static_cast<float>(srgbToLinear(static_cast<double>(c))); }
float clamp01(float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; }

}  // namespace

PbrApprox pbrApproximation(const Material& m, PbrMode mode) {
  PbrApprox p{};
  const float si = clamp01(m.self_illum);
  const bool color_si = m.self_illum_color.has_value();
  const float dim = color_si ? 1.0f : 1.0f - si;
  for (int i = 0; i < 3; ++i) {
    p.base_color[i] = clamp01(lin(clamp01(m.diffuse[i])) * dim);
    p.specular_color[i] = lin(clamp01(m.specular[i]));
    p.emissive[i] =
        color_si ? lin(clamp01((*m.self_illum_color)[i])) : clamp01(si * lin(clamp01(m.diffuse[i])));
  }
  p.base_color[3] = clamp01(m.opacity);
  p.metallic = 0.0f;
  double n = specularExponent(m);
  if (!std::isfinite(n) || n < 1.0) n = 1.0;
  const double n_B = m.shader == Shader::Phong ? 4.0 * n : n;  // a Phong lobe n ≈ a Blinn lobe 4n
  p.roughness = static_cast<float>(roughnessFromBlinnExponent(n_B));
  p.specular_factor = std::isfinite(m.specular_level) ? std::clamp(m.specular_level, 0.0f, 1.0f) : 0.0f;
  p.blend = p.base_color[3] < 1.0f;
  if (mode == PbrMode::Fitted) applyPbrFit(interpolatePbrFit(pbrFitTable(), pbrFitPoint(m)), p);
  return p;
}

GltfPbr writtenGltfPbr(const Material& m, PbrMode mode) { return gltfPbrOf(pbrApproximation(m, mode)); }

GltfPbr gltfPbrOf(const PbrApprox& p) {
  GltfPbr g;
  g.base_color = glm::vec3(p.base_color[0], p.base_color[1], p.base_color[2]);
  g.alpha = p.base_color[3];
  g.blend = p.blend;
  g.metallic = p.metallic;
  g.roughness = p.roughness;
  g.ior = 1.5f;
  g.specular = p.specular_factor;
  g.specular_color = glm::vec3(p.specular_color[0], p.specular_color[1], p.specular_color[2]);
  g.emissive = glm::vec3(p.emissive[0], p.emissive[1], p.emissive[2]);
  return g;
}

Material writtenGltfMaterial(const Material& m, PbrMode mode) {
  Material g = m;
  g.gltf = writtenGltfPbr(m, mode);
  g.opacity = g.gltf->blend ? g.gltf->alpha : 1.0f;
  return g;
}

LinearLight linearLight(glm::vec3 display) {
  LinearLight out;
  const glm::vec3 c = glm::max(display, glm::vec3(0.0f));
  const float m = std::max({c.r, c.g, c.b});
  if (!(m > 0.0f) || !std::isfinite(m)) return out;
  out.color = glm::dvec3(srgbDecode(c.r / m), srgbDecode(c.g / m), srgbDecode(c.b / m));
  out.scale = static_cast<double>(srgbDecode(m));
  return out;
}

Scene writtenGltfScene(const Scene& phong, PbrMode mode) {
  Scene g = phong;
  for (Material& m : g.materials) m = writtenGltfMaterial(m, mode);
  for (LightDesc& l : g.lights) l.color = glm::vec3(linearLight(l.color).value());
  g.ambient = glm::vec3(linearLight(g.ambient).value());
  return g;
}

namespace gltf {

void Builder::addMaterial(size_t i) {
  const Material& m = scene_.materials[i];
  current_material_ = i;
  const std::string where = "material '" + m.name + "'";
  const PbrApprox p = pbrApproximation(m, opt_.pbr);
  tinygltf::Material g;
  g.name = utf8(m.name);
  auto& pbr = g.pbrMetallicRoughness;
  pbr.baseColorFactor = {static_cast<double>(p.base_color[0]), static_cast<double>(p.base_color[1]),
                         static_cast<double>(p.base_color[2]), static_cast<double>(p.base_color[3])};
  pbr.metallicFactor = 0.0;
  pbr.roughnessFactor = static_cast<double>(p.roughness);
  bool has_tex = false;

  if (const auto& d = m.map(MapChannel::Diffuse)) {
    if (addTexture(*d, where, "diffuse", pbr.baseColorTexture) >= 0) {
      has_tex = true;
      // 3ds Max: diffuse = lerp(colour, texel, amount); glTF: texel × factor. At amount 1 the
      // texel replaces the colour, so the factor is white (× 1 − si for mono self-illum), × the
      // fitted base scale as a colour would be (gltf/pbr_fit.h).
      const float dim = m.self_illum_color ? 1.0f : 1.0f - clamp01(m.self_illum);
      const float scale =
          opt_.pbr == PbrMode::Fitted ? interpolatePbrFit(pbrFitTable(), pbrFitPoint(m)).base_scale : 1.0f;
      pbr.baseColorFactor[0] = pbr.baseColorFactor[1] = pbr.baseColorFactor[2] =
          static_cast<double>(clamp01(dim * scale));
      if (d->amount < 0.999f)
        diag_.warn(where,
                   "diffuse map amount " + std::to_string(d->amount) +
                       " < 1 cannot be expressed in glTF (texture × factor); texture used at full strength");
    }
  }
  g.alphaMode = p.blend ? "BLEND" : "OPAQUE";
  g.doubleSided = m.two_sided;
  g.emissiveFactor = {static_cast<double>(p.emissive[0]), static_cast<double>(p.emissive[1]),
                      static_cast<double>(p.emissive[2])};
  if (const auto& si = m.map(MapChannel::SelfIllum)) {
    tinygltf::TextureInfo ti;
    if (addTexture(*si, where, "self-illumination", ti) >= 0) {
      has_tex = true;
      g.emissiveTexture = ti;
      for (int k = 0; k < 3; ++k)
        g.emissiveFactor[static_cast<size_t>(k)] = static_cast<double>(lin(clamp01(m.diffuse[k])));
      diag_.warn(where, "self-illumination map approximated as emissiveTexture × diffuse colour");
    }
  }

  // KHR_materials_specular (approximate).
  {
    tinygltf::Value::Object spec;
    spec["specularFactor"] = tinygltf::Value(static_cast<double>(p.specular_factor));
    spec["specularColorFactor"] =
        numArray({static_cast<double>(p.specular_color[0]), static_cast<double>(p.specular_color[1]),
                  static_cast<double>(p.specular_color[2])});
    if (const auto& sm = m.map(MapChannel::Specular)) {
      tinygltf::TextureInfo ti;
      if (addTexture(*sm, where, "specular", ti) >= 0) {
        has_tex = true;
        tinygltf::Value::Object t;
        t["index"] = tinygltf::Value(ti.index);
        if (ti.texCoord != 0) t["texCoord"] = tinygltf::Value(ti.texCoord);
        if (!ti.extensions.empty()) {
          tinygltf::Value::Object e;
          for (auto& [k, v] : ti.extensions) e[k] = v;
          t["extensions"] = tinygltf::Value(std::move(e));
        }
        spec["specularColorTexture"] = tinygltf::Value(std::move(t));
      }
    }
    g.extensions["KHR_materials_specular"] = tinygltf::Value(std::move(spec));
    ext_used_.insert("KHR_materials_specular");
  }

  // Lossy steps, one line each.
  if (m.ambient != m.diffuse)
    diag_.warn(where,
               "ambient colour differs from diffuse and has no glTF equivalent (kept in extras.phong)");
  if (m.specular_level > 1.0f && opt_.pbr == PbrMode::Formulas)
    diag_.warn(where,
               "specular level " + std::to_string(m.specular_level) + " > 1 clamped to specularFactor 1");
  if (m.soften > 0.0f && m.specular_level > 0.0f)
    diag_.info(where, "soften has no glTF equivalent (kept in extras.phong)");
  if (m.map(MapChannel::Bump))
    diag_.warn(where, "bump map is a height map; glTF needs a normal map: left out");
  if (m.map(MapChannel::Reflection)) diag_.warn(where, "reflection map has no glTF equivalent: left out");
  if (m.map(MapChannel::Opacity))
    diag_.warn(where, "opacity map would need baking into the base colour alpha: left out");
  if (m.map(MapChannel::SpecularLevel))
    diag_.warn(where, "specular-level map has no exact glTF equivalent: left out");
  if (m.map(MapChannel::Glossiness))
    diag_.warn(where, "glossiness map has no exact glTF equivalent: left out");
  if (m.map(MapChannel::Texture2))
    diag_.warn(where, "second texture map (TEX2MAP) has no glTF equivalent: left out");
  if (m.wire) diag_.info(where, "wireframe material written as a solid surface");

  // Exact Phong material.
  json phong = materialToJson(m);
  if (i < source_.size() && source_[i].is_object()) phong["source_3ds"] = source_[i];
  // Added to the JSON document after tinygltf has serialised the model (run()).
  json extras = json::object();
  if (asTinygltfWritesIt(phong))
    extras["phong"] = std::move(phong);
  else
    extras = nullptr;
  material_extras_.push_back(std::move(extras));
  model_.materials.push_back(std::move(g));
  mat_has_texture_.push_back(has_tex);
}

}  // namespace gltf
}  // namespace p3ds
