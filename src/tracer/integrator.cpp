#include "tracer/integrator.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>

#include "model/gltf_brdf.h"
#include "model/shading.h"
#include "model/shading_fast.h"
#include "tracer/prepared_scene.h"
#include "tracer/surface_maps.h"
#include "tracer/vertex_lighting.h"

namespace p3ds::tracer {

glm::vec3 background(const PreparedScene& P, float x, float y) {
  const ImageDesc& im = P.scene->image;
  if (!im.checker) return im.background;
  const float cell = static_cast<float>(im.height) / 8.0f;
  const int cx = static_cast<int>(std::floor(x / cell)), cy = static_cast<int>(std::floor(y / cell));
  return ((cx + cy) & 1) ? glm::vec3(0.3f) : glm::vec3(0.1f);
}

SampleOut traceSample(const PreparedScene& P, Ray ray, float px, float py, int depth, ThreadStats& ts) {
  Hit h;
  if (!nearest(P, ray, 0.0f, h)) {
    SampleOut out;
    out.total = background(P, px, py);
    return out;
  }
  return shadeHit(P, ray, h, px, py, depth, ts);
}

namespace {

// True when the light is not blocked between surface point s and the light (no shadow ray when
// shadows are off). L: the point → light vector; dist: the distance for a point light.
bool lightVisible(const PreparedScene& P, const Hit& h, const Surface& s, const PreparedScene::Light& light,
                  glm::vec3 L, ThreadStats& ts) {
  if (!P.shadows) return true;
  const bool convex = h.kind != Kind::Mesh;
  const float mag = std::max({std::abs(s.P.x), std::abs(s.P.y), std::abs(s.P.z)});
  const float eps = 1e-4f + mag * (1.0f / 131072.0f);
  float dist = std::numeric_limits<float>::max();
  const float gl = glm::dot(L, s.Ng);
  Ray sr;
  sr.o = s.P + (gl >= 0.0f ? eps : -eps) * s.Ng;
  if (light.point) {
    const glm::vec3 to = light.p - sr.o;
    dist = glm::length(to);
    if (!(dist > 0.0f)) return false;
    sr.d = to / dist;
  } else {
    sr.d = glm::normalize(L);
  }
  ++ts.shadow_rays;
  // A convex primitive cannot shadow itself where the light is on the outer side.
  const bool self_skip = convex && gl > 0.0f;
  return !occluded(P, sr, dist, h.kind, self_skip ? h.index : -1);
}

// A hit on a glTF-BRDF material (docs/MODEL.md §15): linear radiance π·f·C·(N·L) over the lights
// + ambient·(1 − metallic)·base + emissive, encoded to display values with the sRGB curve; the
// base colour's alpha (BLEND) composites it over what lies behind, as a viewer blends.
SampleOut shadeGltf(const PreparedScene& P, const Ray& ray, const Hit& h, const Surface& s,
                    const MaterialRuntime& mr, float px, float py, int depth, ThreadStats& ts) {
  SampleOut out;
  out.hit = true;
  const glm::vec3 V = -ray.d;
  const glm::vec3 N = glm::normalize(s.N);
  // A base colour texture: base = factor × the texel decoded from sRGB (the texel is the hit's
  // diffuse colour: amount 1 over a white Phong diffuse, gltf/gltf_reader.h).
  const GltfBrdfParams* gp = &mr.gp;
  const GltfFast* gf = &mr.gf;
  GltfBrdfParams gp_hit;
  GltfFast gf_hit;
  if (!mr.maps.empty()) {
    HitColors hc = baseColors(mr.pm);
    const float footprint = P.footprint_per_t * h.t / std::max(std::abs(glm::dot(N, V)), 0.2f);
    ts.lookups += applySurfaceMaps(mr.maps, s.uv, footprint * s.uv_per_world, hc);
    const glm::vec3 texel(srgbDecode(hc.diffuse.x), srgbDecode(hc.diffuse.y), srgbDecode(hc.diffuse.z));
    gp_hit = gltfBrdfParams(mr.pbr, mr.pbr.base_color * texel);
    gf_hit = makeGltfFast(gp_hit);
    gp = &gp_hit;
    gf = &gf_hit;
  }
  glm::vec3 diffuse(0.0f), specular(0.0f);
  if (P.light_loop) {
    for (const auto& light : P.lights) {
      const glm::vec3 L = light.point ? light.p - s.P : light.p;
      if (glm::dot(L, s.N) <= 0.0f) continue;
      if (!lightVisible(P, h, s, light, L, ts)) continue;
      if (P.fast) {
        const glm::vec3 l = glm::normalize(L);
        const GltfFastValue f = gltfBrdfFast(*gf, N, l, V);
        const glm::vec3 w = static_cast<float>(kPi) * glm::dot(N, l) * light.C;
        diffuse += f.diffuse * w;
        specular += f.specular * w;
      } else {
        const glm::dvec3 n(s.N), l(L), v(V);
        const GltfBrdfValue f = gltfBrdf(*gp, n, l, v);
        const double nl = glm::dot(glm::normalize(n), glm::normalize(l));
        const glm::dvec3 w = kPi * nl * glm::dvec3(light.C);
        diffuse += glm::vec3(f.diffuse * w);
        specular += glm::vec3(f.specular * w);
      }
    }
  }
  if (!P.terms.diffuse) diffuse = glm::vec3(0.0f);
  if (!P.terms.specular) specular = glm::vec3(0.0f);
  const glm::vec3 ambient =
      P.terms.ambient ? P.ambient * glm::vec3((1.0 - gp->metallic) * gp->base) : glm::vec3(0.0f);
  const glm::vec3 emissive = P.terms.diffuse ? mr.emissive : glm::vec3(0.0f);
  const float op = std::clamp(mr.pm.opacity, 0.0f, 1.0f);
  out.total = op * srgbEncode(ambient + diffuse + specular + emissive);
  out.ambient = op * srgbEncode(ambient);
  out.diffuse = op * srgbEncode(diffuse + emissive);
  out.specular = op * srgbEncode(specular);
  if (op < 1.0f && depth < 4) {
    Ray next;
    next.d = ray.d;
    const float mag = std::max({std::abs(s.P.x), std::abs(s.P.y), std::abs(s.P.z)});
    next.o = s.P - (1e-4f + mag * (1.0f / 131072.0f)) * s.Ng;
    const SampleOut behind = traceSample(P, next, px, py, depth + 1, ts);
    out.total += (1.0f - op) * behind.total;
  }
  return out;
}

}  // namespace

SampleOut shadeHit(const PreparedScene& P, const Ray& ray, const Hit& h, float px, float py, int depth,
                   ThreadStats& ts) {
  SampleOut out;
  out.hit = true;
  ++ts.shaded;
  const Surface s = surfaceAt(P, ray, h, P.any_maps);
  const MaterialRuntime& mr = (s.material >= 0 && static_cast<size_t>(s.material) < P.mats.size())
                                  ? P.mats[static_cast<size_t>(s.material)]
                                  : P.default_mat;
  const glm::vec3 V = -ray.d;
  if (mr.gltf) return shadeGltf(P, ray, h, s, mr, px, py, depth, ts);
  // The fast path wants unit vectors: the normal is renormalised (a sphere's local/radius is
  // unit only to a few ulps), V is a camera or transparency ray's unit direction.
  const glm::vec3 N = P.fast ? glm::normalize(s.N) : s.N;
  const float NV = glm::dot(N, V);
  // The exact law's shading point (double, model/shading.h): always on the exact path, and on
  // the fast path only for a light it hands back (N·L ≈ 0, or Blinn with L ≈ −V).
  ShadingPoint sp;
  bool have_sp = false;
  auto exactPoint = [&]() -> const ShadingPoint& {
    if (!have_sp) sp = makeShadingPoint(s.N, V), have_sp = true;
    return sp;
  };
  if (!P.fast) exactPoint();
  HitColors hc = baseColors(mr.pm);
  // The material as shaded here: the prepared one, or with a glossiness map a copy with this
  // hit's exponent (docs/MODEL.md §5.1).
  const PreparedMaterial* pm = &mr.pm;
  const FastMaterial* fm = &mr.fm;
  PreparedMaterial pm_hit;
  FastMaterial fm_hit;
  if (!mr.maps.empty()) {
    const float footprint = P.footprint_per_t * h.t / std::max(std::abs(NV), 0.2f);
    ts.lookups += applySurfaceMaps(mr.maps, s.uv, footprint * s.uv_per_world, hc);
    if (mr.maps.glossiness) {
      ++ts.lookups;
      if (const std::optional<float> g =
              glossinessAt(mr.maps, s.uv, footprint * s.uv_per_world, mr.glossiness)) {
        pm_hit = mr.pm;
        pm_hit.n = std::max(specularExponent(mr.shader, *g), 1.0);
        fm_hit = makeFastMaterial(pm_hit);
        pm = &pm_hit;
        fm = &fm_hit;
      }
    }
  }
  LightAccum acc;
  if (P.light_loop && h.kind == Kind::Mesh && !P.vertex_light.empty()) {
    // Gouraud (tracer/vertex_lighting.h): the vertices' light sums, interpolated.
    acc = vertexLightAt(P.vertex_light, h.mh.mesh, h.mh.triangle, h.mh.u, h.mh.v,
                        seesBack(P.scene->meshes[h.mh.mesh], h.mh.triangle, h.mh.u, h.mh.v, s.N));
  } else if (P.light_loop) {
    for (const auto& light : P.lights) {
      const glm::vec3 L = light.point ? light.p - s.P : light.p;
      // Lights behind the shading normal contribute nothing (docs/MODEL.md §2, step 1): no shadow ray.
      if (glm::dot(L, s.N) <= 0.0f) continue;
      if (!lightVisible(P, h, s, light, L, ts)) continue;
      if (!P.fast || !accumulateLightFast(*fm, N, V, NV, L, light.C, acc))
        accumulateLight(*pm, exactPoint(), L, light.C, acc);
    }
    ts.rejected += acc.rejected;
  }
  const ShadeResult r = !P.fast           ? finish(*pm, hc, acc, P.ambient, P.terms)
                        : mr.maps.empty() ? finishFastUntextured(*pm, acc, P.ambient, P.terms)
                                          : finishFast(*pm, hc, acc, P.ambient, P.terms);
  ts.rejected += r.rejected;
  const float op = std::clamp(hc.opacity, 0.0f, 1.0f);
  out.total = r.total;
  if (P.terms.ambient) out.ambient = op * r.ambient;
  if (P.terms.diffuse) out.diffuse = op * (r.diffuse + r.self_illum);
  if (P.terms.specular) out.specular = r.specular;
  if (op < 1.0f && depth < 4) {
    Ray next;
    next.d = ray.d;
    const float mag = std::max({std::abs(s.P.x), std::abs(s.P.y), std::abs(s.P.z)});
    next.o = s.P - (1e-4f + mag * (1.0f / 131072.0f)) * s.Ng;  // just behind the surface
    const SampleOut behind = traceSample(P, next, px, py, depth + 1, ts);
    out.total += (1.0f - op) * behind.total;
  }
  return out;
}

}  // namespace p3ds::tracer
