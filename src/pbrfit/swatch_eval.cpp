// The swatch at pixel centres (pbrfit/swatch_eval.h). The camera ray is the tracer's
// (tracer/camera.cpp: s = (2(x + ½)/size − 1)·tan 15°, t = (1 − 2(y + ½)/size)·tan 15°,
// d = normalize(s·r + t·u + f)), evaluated in double; the sphere hit solves |o + t d| = 1.
#include "pbrfit/swatch_eval.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "gltf/gltf_writer.h"
#include "model/gltf_brdf.h"
#include "scene/default_view.h"

namespace p3ds {

std::vector<SwatchPixel> swatchPixels(int size) {
  std::vector<SwatchPixel> out;
  const double dist = static_cast<double>(swatchCameraDistance());
  const double tan_half = std::tan(kPi / 12.0);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      if (!swatchPixelOnSphere(size, x, y)) continue;
      const double sx = (2.0 * (x + 0.5) / size - 1.0) * tan_half;
      const double sy = (1.0 - 2.0 * (y + 0.5) / size) * tan_half;
      const glm::dvec3 d = glm::normalize(glm::dvec3(sx, sy, -1.0));
      const glm::dvec3 o(0.0, 0.0, dist);
      const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
      const double disc = b * b - c;
      if (disc < 0.0) continue;  // cannot happen for a pixel wholly on the silhouette
      const double t = -b - std::sqrt(disc);
      SwatchPixel p;
      p.x = x, p.y = y;
      p.N = glm::normalize(o + t * d);
      p.V = -d;
      out.push_back(p);
    }
  return out;
}

SwatchLighting slotLighting() {
  SwatchLighting l;
  l.name = "slot";
  l.lights.push_back({glm::normalize(glm::vec3(-1.0f, 1.0f, 1.0f)), glm::vec3(1.0f)});
  l.lights.push_back({glm::normalize(glm::vec3(1.0f, -1.0f, -1.0f)), glm::vec3(0.6f)});
  return l;
}

SwatchLighting keyLighting(double elevation_deg) {
  SwatchLighting l;
  l.name = "key " + std::to_string(static_cast<int>(std::lround(elevation_deg)));
  const double e = elevation_deg * kPi / 180.0;
  const double s = std::sin(e) / std::sqrt(2.0);
  l.lights.push_back({glm::vec3(glm::dvec3(-s, s, std::cos(e))), glm::vec3(1.0f)});
  return l;
}

std::vector<PhongPixel> phongSwatch(const Material& m, const std::vector<SwatchPixel>& px,
                                    const SwatchLighting& lighting) {
  const PreparedMaterial pm = prepare(m);
  std::vector<PhongPixel> out(px.size());
  for (size_t i = 0; i < px.size(); ++i) {
    const ShadeResult r =
        shade(pm, glm::vec3(px[i].N), glm::vec3(px[i].V), lighting.lights, lighting.ambient);
    out[i].display = glm::dvec3(clampOutput(r.total));
    out[i].specular = std::max({r.specular.x, r.specular.y, r.specular.z});
  }
  return out;
}

LitPixels litPixels(const std::vector<SwatchPixel>& px, const SwatchLighting& lighting) {
  LitPixels out;
  out.ambient = linearLight(lighting.ambient).value();  // as gltf/gltf_writer.h writtenGltfScene
  out.first.reserve(px.size() + 1);
  for (const SwatchPixel& p : px) {
    out.first.push_back(static_cast<uint32_t>(out.terms.size()));
    for (const LightSample& l : lighting.lights) {
      const glm::dvec3 L = glm::normalize(glm::dvec3(l.L));
      const double NL = glm::dot(p.N, L);
      if (NL <= 0.0) continue;
      const glm::dvec3 H = glm::normalize(L + p.V);
      const glm::dvec3 x = glm::cross(p.N, H);
      out.terms.push_back({NL, glm::dot(p.N, p.V), glm::dot(p.N, H), glm::dot(x, x), glm::dot(p.V, H),
                           linearLight(l.C).value()});
    }
  }
  out.first.push_back(static_cast<uint32_t>(out.terms.size()));
  return out;
}

// The sum of model/gltf_brdf.h gltfBrdf over the precomputed cosines: the same formulas.
std::vector<glm::dvec3> gltfSwatch(const GltfPbr& g, const LitPixels& lit) {
  const GltfBrdfParams p = gltfBrdfParams(g);
  const glm::dvec3 base = lit.ambient * ((1.0 - p.metallic) * p.base) + glm::dvec3(g.emissive);
  const glm::dvec3 f90_d(p.f90_dielectric);
  std::vector<glm::dvec3> out(lit.size());
  for (size_t i = 0; i < out.size(); ++i) {
    glm::dvec3 c = base;
    for (uint32_t k = lit.first[i]; k < lit.first[i + 1]; ++k) {
      const LitPixels::Term& t = lit.terms[k];
      const double DV = ggxD(p.alpha2, t.NH, t.sin2_NH) * smithVisibility(p.alpha2, t.NL, t.NV);
      const glm::dvec3 F_d = schlickFresnel(p.f0_dielectric, f90_d, t.VH);
      const glm::dvec3 F_m = schlickFresnel(p.base, glm::dvec3(1.0), t.VH);
      const double max_fd = std::max({F_d.x, F_d.y, F_d.z});
      const glm::dvec3 dielectric = F_d * DV + (1.0 - max_fd) * p.base / kPi;
      const glm::dvec3 f = (1.0 - p.metallic) * dielectric + p.metallic * (F_m * DV);
      c += kPi * t.NL * f * t.C;
    }
    out[i] = glm::dvec3(srgbEncode(glm::vec3(c)));
  }
  return out;
}

std::vector<glm::dvec3> gltfSwatch(const GltfPbr& g, const std::vector<SwatchPixel>& px,
                                   const SwatchLighting& lighting) {
  return gltfSwatch(g, litPixels(px, lighting));
}

}  // namespace p3ds
