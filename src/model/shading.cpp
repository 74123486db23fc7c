// The 3ds Max Phong/Blinn law. Source of every formula: the 3ds Max SDK sample shaders
// (stdShaders.cpp, Phong/Blinn Illum(); shaderUtil.h SoftSpline2), as docs/MODEL.md §2 states
// them. The numerics follow docs/MODEL.md §7: every vector normalised here, the cosine clamped to [0,1]
// before the power, no pow of a negative base, n ≥ 1, non-finite input replaced and counted.
#include "model/shading.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "core/diag.h"

namespace p3ds {
namespace {

constexpr float kMaxLevel = 9.99f;  // SDK Update(): specular level clamped to [0, 9.99]

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

float clampf(float v, float lo, float hi, float fallback) {
  if (!std::isfinite(v)) return std::isnan(v) ? fallback : (v > 0 ? hi : lo);
  return std::clamp(v, lo, hi);
}

glm::vec3 clamp01(glm::vec3 v, glm::vec3 fallback) {
  return {clampf(v.x, 0.0f, 1.0f, fallback.x), clampf(v.y, 0.0f, 1.0f, fallback.y),
          clampf(v.z, 0.0f, 1.0f, fallback.z)};
}

// Normalises a float vector in double. Float magnitudes (denormal 1.4e-45 up to 3.4e38)
// square to 2e-90 .. 1.2e77, well inside double's normal range, so no pre-scaling is needed.
bool normalize3(glm::vec3 v, double out[3]) {
  if (!finite3(v)) return false;
  const double x = static_cast<double>(v.x), y = static_cast<double>(v.y), z = static_cast<double>(v.z);
  const double len2 = x * x + y * y + z * z;
  if (!(len2 > 0.0)) return false;
  const double inv = 1.0 / std::sqrt(len2);
  out[0] = x * inv;
  out[1] = y * inv;
  out[2] = z * inv;
  return true;
}

double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Long-double helpers: the ill-conditioned cases of the float path (N·L of nearly
// perpendicular vectors, the Blinn half vector for L ≈ −V) and the reference evaluation.
using LD = long double;
bool normalizeLD(glm::vec3 v, LD out[3]) {
  if (!finite3(v)) return false;
  const LD x = static_cast<LD>(v.x), y = static_cast<LD>(v.y), z = static_cast<LD>(v.z);
  const LD len = std::sqrt(x * x + y * y + z * z);
  if (!(len > 0)) return false;
  out[0] = x / len;
  out[1] = y / len;
  out[2] = z / len;
  return true;
}
LD dotLD(const LD a[3], const LD b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A float value from a double, finite: NaN → 0, ±overflow → ±FLT_MAX.
float toFiniteFloat(double v) {
  if (std::isnan(v)) return 0.0f;
  return static_cast<float>(std::clamp(v, -static_cast<double>(FLT_MAX), static_cast<double>(FLT_MAX)));
}

glm::vec3 cleanColor(glm::vec3 v, uint32_t& rejected) { return cleanVec(v, 0.0f, 1.0f, rejected); }
glm::vec3 cleanAccum(glm::vec3 v, uint32_t& rejected) { return cleanVec(v, 0.0f, FLT_MAX, rejected); }

bool isBlinn(SpecularPath p) {
  return p == SpecularPath::BlinnSoften || p == SpecularPath::BlinnInside || p == SpecularPath::BlinnOutside;
}

}  // namespace

double specularExponent(Shader shader, float glossiness) {
  const float g = clampf(glossiness, 0.0f, 1.0f, 0.1f);
  const double n = std::exp2(10.0 * static_cast<double>(g));  // 2^(10g), 1 .. 1024
  return shader == Shader::Blinn ? 4.0 * n : n;
}

double specularExponent(const Material& m) {
  if (m.exponent_override) return static_cast<double>(*m.exponent_override);
  return specularExponent(m.shader, m.glossiness);
}

double softenFactor(double r) {
  r = std::clamp(r, 0.0, 1.0);
  return r * (2.0 - r);
}

double safePow(double x, double n) {
  if (!(x > 0.0)) return 0.0;  // also NaN
  if (x >= 1.0) return 1.0;
  const double e = n * std::log2(x);  // ≤ 0
  // Below 2^-100 the value is invisible in any output (8-bit or float) and would only breed
  // denormals in the colour products that follow (docs/PERFORMANCE.md): flush it to 0.
  return e < -100.0 ? 0.0 : std::exp2(e);
}

Material sanitizeMaterial(const Material& in, Diagnostics& diag, const std::string& where) {
  Material m = in;
  const Material def;
  auto at = [&](const char* key) { return where.empty() ? std::string(key) : where + "/" + key; };
  auto fixScalar = [&](float& v, float lo, float hi, float fallback, const char* key) {
    if (std::isnan(v)) {
      diag.warn(at(key), "value is NaN; using the default " + std::to_string(fallback));
      v = fallback;
    } else if (v < lo || v > hi) {
      const float c = std::clamp(v, lo, hi);
      diag.warn(at(key), "value " + std::to_string(v) + " outside [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "]; clamped to " + std::to_string(c));
      v = c;
    }
  };
  auto fixColor = [&](glm::vec3& c, glm::vec3 fallback, const char* key) {
    for (int i = 0; i < 3; ++i) fixScalar(c[i], 0.0f, 1.0f, fallback[i], key);
  };
  fixColor(m.ambient, def.ambient, "ambient");
  fixColor(m.diffuse, def.diffuse, "diffuse");
  fixColor(m.specular, def.specular, "specular");
  fixScalar(m.specular_level, 0.0f, kMaxLevel, def.specular_level, "specular_level");
  fixScalar(m.glossiness, 0.0f, 1.0f, def.glossiness, "glossiness");
  fixScalar(m.soften, 0.0f, 1.0f, def.soften, "soften");
  fixScalar(m.k, 0.0f, 1.0f, def.k, "k");
  fixScalar(m.self_illum, 0.0f, 1.0f, def.self_illum, "self_illum");
  fixScalar(m.opacity, 0.0f, 1.0f, def.opacity, "opacity");
  if (m.self_illum_color) fixColor(*m.self_illum_color, glm::vec3(0.0f), "self_illum");
  if (m.exponent_override) {
    float& n = *m.exponent_override;
    if (!std::isfinite(n) || n <= 0.0f) {
      diag.warn(at("exponent"),
                "specular exponent " + std::to_string(n) + " is not a usable power; no highlight");
      m.exponent_override.reset();
      m.specular_level = 0.0f;
    } else if (n < 1.0f) {
      diag.warn(at("exponent"), "specular exponent " + std::to_string(n) + " below 1; using 1");
      n = 1.0f;
    }
  }
  for (size_t i = 0; i < kMapChannelCount; ++i) {
    auto& map = m.maps[i];
    if (!map) continue;
    const std::string mk = std::string("maps/") + mapChannelName(static_cast<MapChannel>(i));
    auto mkey = [&](const char* key) { return mk + "/" + key; };
    auto fixMap = [&](float& v, float lo, float hi, float fallback, const std::string& key) {
      if (std::isnan(v)) {
        diag.warn(at(key.c_str()), "value is NaN; using " + std::to_string(fallback));
        v = fallback;
      } else if (v < lo || v > hi) {
        const float c = std::clamp(v, lo, hi);
        diag.warn(at(key.c_str()),
                  "value " + std::to_string(v) + " out of range; clamped to " + std::to_string(c));
        v = c;
      }
    };
    fixMap(map->amount, 0.0f, 1.0f, 1.0f, mkey("amount"));
    fixMap(map->blur, 0.0f, 1.0f, 0.0f, mkey("blur"));
    for (int a = 0; a < 2; ++a) {
      float& s = map->uv_scale[a];
      if (!std::isfinite(s) || s == 0.0f) {
        diag.warn(at(mkey("uv_scale").c_str()), "scale " + std::to_string(s) + " is unusable; using 1");
        s = 1.0f;
      }
      float& o = map->uv_offset[a];
      if (!std::isfinite(o)) {
        diag.warn(at(mkey("uv_offset").c_str()), "offset is not finite; using 0");
        o = 0.0f;
      }
    }
    if (!std::isfinite(map->uv_rotation_deg)) {
      diag.warn(at(mkey("uv_rotation_deg").c_str()), "rotation is not finite; using 0");
      map->uv_rotation_deg = 0.0f;
    }
  }
  return m;
}

PreparedMaterial prepare(const Material& m) {
  PreparedMaterial pm;
  const Material def;
  pm.ambient = clamp01(m.ambient, def.ambient);
  pm.diffuse = clamp01(m.diffuse, def.diffuse);
  pm.specular = clamp01(m.specular, def.specular);
  pm.level = clampf(m.specular_level, 0.0f, kMaxLevel, 0.0f);
  pm.opacity = clampf(m.opacity, 0.0f, 1.0f, 1.0f);
  pm.self_illum = clampf(m.self_illum, 0.0f, 1.0f, 0.0f);
  if (m.self_illum_color) {
    pm.self_illum_mode = SelfIllumMode::Color;
    pm.self_illum_color = clamp01(*m.self_illum_color, glm::vec3(0.0f));
  } else if (pm.self_illum > 0.0f || m.map(MapChannel::SelfIllum)) {
    pm.self_illum_mode = SelfIllumMode::Mono;
  }

  // Exponent: n ≥ 1 always; an unusable override means no highlight (docs/MODEL.md §7).
  bool usable = true;
  double n = specularExponent(m);
  if (!std::isfinite(n) || n <= 0.0) {
    usable = false;
    n = 1.0;
  }
  pm.n = std::max(n, 1.0);

  const bool has_level = pm.level > 0.0f || m.map(MapChannel::SpecularLevel).has_value();
  if (!usable || !has_level) {
    pm.path = SpecularPath::None;
    return pm;
  }
  const bool blinn = m.shader == Shader::Blinn;
  const float soften = clampf(m.soften, 0.0f, 1.0f, 0.0f);
  switch (m.k_mode) {
    case KMode::Soften:
      if (soften > 0.0f) {
        pm.path = blinn ? SpecularPath::BlinnSoften : SpecularPath::PhongSoften;
        pm.soften = static_cast<double>(soften);
        pm.inv_soften = 1.0 / static_cast<double>(soften);
      } else {
        pm.path = blinn ? SpecularPath::BlinnInside : SpecularPath::PhongInside;  // k = 1
        pm.k = 1.0;
      }
      break;
    case KMode::InsideConst:
      pm.path = blinn ? SpecularPath::BlinnInside : SpecularPath::PhongInside;
      pm.k = static_cast<double>(clampf(m.k, 0.0f, 1.0f, 1.0f));
      break;
    case KMode::OutsideConst:
      pm.path = blinn ? SpecularPath::BlinnOutside : SpecularPath::PhongOutside;
      pm.k = static_cast<double>(clampf(m.k, 0.0f, 1.0f, 1.0f));
      break;
  }
  return pm;
}

ShadingPoint makeShadingPoint(glm::vec3 N, glm::vec3 V) {
  ShadingPoint sp;
  sp.valid = normalize3(N, sp.N) && normalize3(V, sp.V);
  sp.NV = sp.valid ? dot3(sp.N, sp.V) : 0.0;
  sp.N_in = N;
  sp.V_in = V;
  return sp;
}

double accumulateLight(const PreparedMaterial& pm, const ShadingPoint& sp, glm::vec3 L, glm::vec3 C,
                       LightAccum& acc) {
  double l[3];
  if (!sp.valid || !normalize3(L, l)) {
    ++acc.rejected;
    return 0.0;
  }
  double c3[3] = {static_cast<double>(C.x), static_cast<double>(C.y), static_cast<double>(C.z)};
  for (double& ch : c3) {
    if (!std::isfinite(ch) || ch < 0.0) {  // NaN, Inf or a negative ("dark") light: contributes 0
      ++acc.rejected;
      ch = 0.0;
    }
  }
  double NL = dot3(sp.N, l);
  // N·L of nearly perpendicular vectors carries an absolute error of ~1e-16 in double (the
  // normalisations' rounding); below 1e-6 recompute it in long double, because the soften
  // factor r = N·L/soften and the gate N·L > 0 depend on its relative accuracy.
  if (std::abs(NL) < 1e-6) {
    LD n_ld[3] = {0, 0, 0}, l_ld[3] = {0, 0, 0};
    normalizeLD(sp.N_in, n_ld);
    normalizeLD(L, l_ld);
    NL = static_cast<double>(dotLD(n_ld, l_ld));
  }
  if (!(NL > 0.0)) return 0.0;  // 1. skip the light when N·L ≤ 0
  const double nl = std::min(NL, 1.0);

  // 2. diffuse accumulator += (N·L)·C (kL = N·L for default lights: contrast 0, soft edge 0).
  for (int i = 0; i < 3; ++i)
    acc.diffuse[i] = toFiniteFloat(static_cast<double>(acc.diffuse[i]) + nl * c3[i]);

  if (pm.path == SpecularPath::None) return 0.0;

  // 3. the cosine of the lobe.
  double c;
  if (isBlinn(pm.path)) {
    // H = normalize(L + V); N·H = (N·L + N·V) / |L + V|. L = −V gives |L + V| = 0: no highlight.
    const double h[3] = {l[0] + sp.V[0], l[1] + sp.V[1], l[2] + sp.V[2]};
    const double hl2 = dot3(h, h);
    if (hl2 < 1e-6) {
      // L ≈ −V: L + V cancels and H's direction is set by the rounding of the normalisations;
      // the exponent (up to 4096) would amplify it. Recompute N·H in long double.
      LD n_ld[3] = {0, 0, 0}, l_ld[3] = {0, 0, 0}, v_ld[3] = {0, 0, 0};
      normalizeLD(sp.N_in, n_ld);
      normalizeLD(L, l_ld);
      normalizeLD(sp.V_in, v_ld);
      const LD hh[3] = {l_ld[0] + v_ld[0], l_ld[1] + v_ld[1], l_ld[2] + v_ld[2]};
      const LD hlen = std::sqrt(dotLD(hh, hh));
      if (!(hlen > 0)) return 0.0;
      c = static_cast<double>(dotLD(n_ld, hh) / hlen);
    } else {
      c = (NL + sp.NV) / std::sqrt(hl2);
    }
  } else {
    // R = 2(N·L)N − L, so R·V = 2(N·L)(N·V) − L·V.
    c = 2.0 * NL * sp.NV - dot3(l, sp.V);
  }
  if (!(c > 0.0)) return 0.0;
  c = std::min(c, 1.0);  // |c| ≤ 1 for unit vectors; rounding can exceed it by an ulp

  double lobe;
  switch (pm.path) {
    case SpecularPath::PhongSoften:
    case SpecularPath::BlinnSoften:
      // Soften: only where N·L < soften, c ← c·s(N·L/soften), s(r) = r(2−r) — inside the power.
      if (nl < pm.soften) c *= softenFactor(nl * pm.inv_soften);
      lobe = safePow(c, pm.n);
      break;
    case SpecularPath::PhongInside:
    case SpecularPath::BlinnInside:
      lobe = safePow(pm.k * c, pm.n);  // the paper's literal max(k·(R·V),0)^n, k ∈ [0,1]
      break;
    case SpecularPath::PhongOutside:
    case SpecularPath::BlinnOutside:
      lobe = pm.k * safePow(c, pm.n);  // the textbook k·max(R·V,0)^n
      break;
    default:
      return 0.0;
  }
  if (lobe <= 0.0) return 0.0;
  // specular accumulator += lobe·C (the level is applied in finish(): it is the same for every
  // light of a hit, so level·Σ lobe·C = Σ level·lobe·C as in the SDK).
  for (int i = 0; i < 3; ++i)
    acc.specular[i] = toFiniteFloat(static_cast<double>(acc.specular[i]) + lobe * c3[i]);
  return lobe;
}

HitColors baseColors(const PreparedMaterial& pm) {
  HitColors hc;
  hc.ambient = pm.ambient;
  hc.diffuse = pm.diffuse;
  hc.specular = pm.specular;
  hc.level = pm.level;
  hc.opacity = pm.opacity;
  hc.self_illum = pm.self_illum;
  return hc;
}

ShadeResult finish(const PreparedMaterial& pm, const HitColors& hc_in, const LightAccum& acc_in,
                   glm::vec3 scene_ambient, TermMask terms) {
  ShadeResult r;
  uint32_t rej = 0;
  const glm::vec3 amb_col = cleanColor(hc_in.ambient, rej);
  const glm::vec3 dif_col = cleanColor(hc_in.diffuse, rej);
  const glm::vec3 spe_col = cleanColor(hc_in.specular, rej);
  const float level = cleanScalar(hc_in.level, 0.0f, kMaxLevel, rej);
  const float opacity = std::isfinite(hc_in.opacity) ? std::clamp(hc_in.opacity, 0.0f, 1.0f) : (++rej, 1.0f);
  const float si_in = cleanScalar(hc_in.self_illum, 0.0f, 1.0f, rej);
  const glm::vec3 ambient_light = cleanAccum(scene_ambient, rej);
  const glm::vec3 acc_d = cleanAccum(acc_in.diffuse, rej);
  const glm::vec3 acc_s = cleanAccum(acc_in.specular, rej);

  // 4. self-illumination: mono si shows si·diffuse and dims ambient and diffuse by (1 − si);
  //    colour mode adds the colour and dims nothing.
  double scale = 1.0;
  glm::dvec3 self(0.0);
  if (pm.self_illum_mode == SelfIllumMode::Mono) {
    scale = 1.0 - static_cast<double>(si_in);
    self = static_cast<double>(si_in) * glm::dvec3(dif_col);
  } else if (pm.self_illum_mode == SelfIllumMode::Color) {
    self = glm::dvec3(pm.self_illum_color);
  }
  // 5. the terms.
  const glm::dvec3 A = scale * glm::dvec3(ambient_light) * glm::dvec3(amb_col);
  const glm::dvec3 D = scale * glm::dvec3(acc_d) * glm::dvec3(dif_col);
  const glm::dvec3 S = static_cast<double>(level) * glm::dvec3(acc_s) * glm::dvec3(spe_col);
  // 6. final = opacity·(ambient + diffuse + self) + specular: highlights are not dimmed.
  glm::dvec3 lit(0.0);
  if (terms.ambient) lit += A;
  if (terms.diffuse) lit += D + self;
  glm::dvec3 total = static_cast<double>(opacity) * lit;
  if (terms.specular) total += S;
  for (int i = 0; i < 3; ++i) {
    r.ambient[i] = toFiniteFloat(A[i]);
    r.diffuse[i] = toFiniteFloat(D[i]);
    r.self_illum[i] = toFiniteFloat(self[i]);
    r.specular[i] = toFiniteFloat(S[i]);
    r.total[i] = toFiniteFloat(total[i]);
  }
  r.rejected = rej;
  return r;
}

glm::vec3 clampOutput(glm::vec3 c) {
  for (int i = 0; i < 3; ++i) c[i] = std::isnan(c[i]) ? 0.0f : std::clamp(c[i], 0.0f, 1.0f);
  return c;
}

ShadeResult shade(const PreparedMaterial& pm, glm::vec3 N, glm::vec3 V, std::span<const LightSample> lights,
                  glm::vec3 scene_ambient, TermMask terms) {
  const ShadingPoint sp = makeShadingPoint(N, V);
  LightAccum acc;
  for (const LightSample& ls : lights) accumulateLight(pm, sp, ls.L, ls.C, acc);
  ShadeResult r = finish(pm, baseColors(pm), acc, scene_ambient, terms);
  r.rejected += acc.rejected;
  return r;
}

// ---- reference -------------------------------------------------------------------------------

namespace {
LD clampLD(LD v, LD lo, LD hi) { return v < lo ? lo : (v > hi ? hi : v); }
}  // namespace

ReferenceResult shadeReference(const Material& m, glm::vec3 Nf, glm::vec3 Vf,
                               std::span<const LightSample> lights, glm::vec3 scene_ambient, TermMask terms) {
  ReferenceResult out{};
  // Exponent, straight from the law.
  const LD g = clampLD(static_cast<LD>(m.glossiness), 0, 1);
  LD n = m.exponent_override ? static_cast<LD>(*m.exponent_override) : std::exp2(10.0L * g);
  bool spec_on = m.specular_level > 0.0f || m.map(MapChannel::SpecularLevel).has_value();
  if (!m.exponent_override && m.shader == Shader::Blinn) n *= 4;
  if (m.exponent_override && !(n > 0)) spec_on = false;
  if (n < 1) n = 1;
  const LD level = clampLD(static_cast<LD>(m.specular_level), 0, 9.99L);
  const LD soften = clampLD(static_cast<LD>(m.soften), 0, 1);
  const LD k = clampLD(static_cast<LD>(m.k), 0, 1);

  LD N[3], V[3];
  LD accD[3] = {0, 0, 0}, accS[3] = {0, 0, 0};
  if (normalizeLD(Nf, N) && normalizeLD(Vf, V)) {
    for (const LightSample& ls : lights) {
      LD L[3];
      if (!normalizeLD(ls.L, L)) continue;
      LD C[3];
      for (int i = 0; i < 3; ++i)
        C[i] = (std::isfinite(ls.C[i]) && ls.C[i] >= 0) ? static_cast<LD>(ls.C[i]) : 0;
      const LD NL = dotLD(N, L);
      if (NL <= 0) continue;
      for (int i = 0; i < 3; ++i) accD[i] += std::min(NL, 1.0L) * C[i];
      if (!spec_on) continue;
      LD c;
      if (m.shader == Shader::Blinn) {
        LD H[3] = {L[0] + V[0], L[1] + V[1], L[2] + V[2]};
        const LD hl = std::sqrt(dotLD(H, H));
        if (!(hl > 0)) continue;
        for (LD& h : H) h /= hl;
        c = dotLD(N, H);
      } else {
        LD R[3];
        for (int i = 0; i < 3; ++i) R[i] = 2 * NL * N[i] - L[i];
        c = dotLD(R, V);
      }
      if (c <= 0) continue;
      c = std::min(c, 1.0L);
      LD lobe;
      if (m.k_mode == KMode::Soften) {
        if (soften > 0 && NL < soften) {
          const LD r = NL / soften;
          c *= r * (2 - r);
        }
        lobe = std::pow(c, n);
      } else if (m.k_mode == KMode::InsideConst) {
        lobe = std::pow(k * c, n);
      } else {
        lobe = k * std::pow(c, n);
      }
      for (int i = 0; i < 3; ++i) accS[i] += level * lobe * C[i];
    }
  }
  const glm::vec3 amb = glm::clamp(m.ambient, 0.0f, 1.0f), dif = glm::clamp(m.diffuse, 0.0f, 1.0f),
                  spe = glm::clamp(m.specular, 0.0f, 1.0f);
  const LD si = clampLD(static_cast<LD>(m.self_illum), 0, 1);
  const LD op = clampLD(static_cast<LD>(m.opacity), 0, 1);
  for (int i = 0; i < 3; ++i) {
    LD scale = 1, self = 0;
    if (m.self_illum_color) {
      self = clampLD(static_cast<LD>((*m.self_illum_color)[i]), 0, 1);
    } else {
      scale = 1 - si;
      self = si * static_cast<LD>(dif[i]);
    }
    const LD sa = std::isfinite(scene_ambient[i]) ? std::max(static_cast<LD>(scene_ambient[i]), 0.0L) : 0;
    out.ambient[i] = scale * sa * static_cast<LD>(amb[i]);
    out.diffuse[i] = scale * accD[i] * static_cast<LD>(dif[i]);
    out.self_illum[i] = self;
    out.specular[i] = accS[i] * static_cast<LD>(spe[i]);
    LD lit = 0;
    if (terms.ambient) lit += out.ambient[i];
    if (terms.diffuse) lit += out.diffuse[i] + self;
    out.total[i] = op * lit + (terms.specular ? out.specular[i] : 0);
  }
  return out;
}

}  // namespace p3ds
