#include "tracer/packet.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include "model/shading.h"
#include "model/shading_fast.h"
#include "tracer/prepared_scene.h"

namespace p3ds::tracer {

P3DS_SIMD_CLONES void nearestPacket(const PreparedScene& P, glm::vec3 o, const float* __restrict dx,
                                    const float* __restrict dy, const float* __restrict dz, int n,
                                    PacketHits& __restrict ph) {
  // Local arrays, copied out at the end: GCC if-converts (and so vectorises) the conditional
  // updates below only on storage it knows it may read and write unconditionally.
  alignas(64) float tb[kPacket];
  alignas(64) int32_t idx[kPacket];
  alignas(64) int32_t kind[kPacket];
  for (int k = 0; k < kPacket; ++k) {
    tb[k] = std::numeric_limits<float>::infinity();
    idx[k] = -1;
    kind[k] = kLaneSphere;
  }
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    const SphereGeom& g = P.spheres[i];
    const glm::vec3 f = o - g.center;
    const float c = glm::dot(f, f) - g.r2;
    const int32_t id = static_cast<int32_t>(i);
    for (int k = 0; k < kPacket; ++k) {
      const float b = f.x * dx[k] + f.y * dy[k] + f.z * dz[k];
      const float gx = f.x - b * dx[k], gy = f.y - b * dy[k], gz = f.z - b * dz[k];
      const float disc = g.r2 - (gx * gx + gy * gy + gz * gz);
      const float sq = std::sqrt(std::max(disc, 0.0f));
      const float q = b > 0.0f ? -b - sq : -b + sq;
      const float t0 = c / q, t1 = q;
      const float lo = std::min(t0, t1), hi = std::max(t0, t1);
      const float t = lo > 0.0f ? lo : hi;
      const bool hit = disc >= 0.0f && q != 0.0f && t > 0.0f && t < tb[k];
      tb[k] = hit ? t : tb[k];
      idx[k] = hit ? id : idx[k];
      kind[k] = hit ? kLaneSphere : kind[k];
    }
  }
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    const BoxGeom& g = P.boxes[i];
    const glm::vec3 ol = g.Rt * (o - g.center);
    const glm::mat3& R = g.Rt;
    const int32_t id = static_cast<int32_t>(i);
    for (int k = 0; k < kPacket; ++k) {
      // d' = Rt·d (glm: R[col][row]).
      const float lx = R[0][0] * dx[k] + R[1][0] * dy[k] + R[2][0] * dz[k];
      const float ly = R[0][1] * dx[k] + R[1][1] * dy[k] + R[2][1] * dz[k];
      const float lz = R[0][2] * dx[k] + R[1][2] * dy[k] + R[2][2] * dz[k];
      const float ix = 1.0f / lx, iy = 1.0f / ly, iz = 1.0f / lz;
      const float ax = (-g.half.x - ol.x) * ix, bx = (g.half.x - ol.x) * ix;
      const float ay = (-g.half.y - ol.y) * iy, by = (g.half.y - ol.y) * iy;
      const float az = (-g.half.z - ol.z) * iz, bz = (g.half.z - ol.z) * iz;
      const float tn = std::max(std::max(std::min(ax, bx), std::min(ay, by)), std::min(az, bz));
      const float tf = std::min(std::min(std::max(ax, bx), std::max(ay, by)), std::max(az, bz));
      const float t = tn > 0.0f ? tn : tf;
      const bool hit = tn <= tf && t > 0.0f && t < tb[k];
      tb[k] = hit ? t : tb[k];
      idx[k] = hit ? id : idx[k];
      kind[k] = hit ? kLaneBox : kind[k];
    }
  }
  for (int k = 0; k < kPacket; ++k) {
    ph.t[k] = tb[k];
    ph.index[k] = idx[k];
    ph.kind[k] = kind[k];
  }
  if (P.has_meshes) {
    for (int k = 0; k < n; ++k) {
      const Ray ray{o, glm::vec3(dx[k], dy[k], dz[k])};
      MeshHit& mh = ph.mesh[k];
      if (P.meshes.intersect(ray, 0.0f, ph.t[k], mh)) {
        ph.t[k] = mh.t;
        ph.index[k] = static_cast<int32_t>(mh.mesh);
        ph.kind[k] = kLaneMesh;
      }
    }
  }
}

Hit laneHit(const PreparedScene& P, glm::vec3 o, const float* dx, const float* dy, const float* dz,
            const PacketHits& ph, int k) {
  Hit h;
  h.t = ph.t[k];
  h.index = ph.index[k];
  const glm::vec3 d(dx[k], dy[k], dz[k]);
  if (ph.kind[k] == kLaneSphere) {
    h.kind = Kind::Sphere;
    h.local = (o - P.spheres[static_cast<size_t>(h.index)].center) + h.t * d;
  } else if (ph.kind[k] == kLaneBox) {
    h.kind = Kind::Box;
    const BoxGeom& g = P.boxes[static_cast<size_t>(h.index)];
    h.local = g.Rt * (o - g.center) + h.t * (g.Rt * d);
    // The face hit: the axis where the point is closest to the slab, relative to its size.
    float best = -1.0f;
    for (int a = 0; a < 3; ++a) {
      const float r = std::abs(h.local[a]) / g.half[a];
      if (r > best) {
        best = r;
        h.axis = a;
      }
    }
    h.sign = h.local[h.axis] >= 0.0f ? 1.0f : -1.0f;
  } else {
    h.kind = Kind::Mesh;
    h.mh = ph.mesh[k];
  }
  return h;
}

namespace {

// The per-lane state of shadePacket(), in structure-of-arrays form.
struct PacketLanes {
  alignas(64) float nx[kPacket], ny[kPacket], nz[kPacket], qx[kPacket], qy[kPacket], qz[kPacket];
  alignas(64) float vx[kPacket], vy[kPacket], vz[kPacket], on[kPacket];
  alignas(64) float n[kPacket], kin[kPacket], kout[kPacket], soft[kPacket], isoft[kPacket], blinn[kPacket];
  alignas(64) float dr[kPacket], dg[kPacket], db[kPacket], sr[kPacket], sg[kPacket], sb[kPacket];
  alignas(64) float base[kPacket], wspec[kPacket];
  alignas(64) int32_t hand_back[kPacket], mi[kPacket];
};

// One light over the lanes: the diffuse sum, and each lane's lobe base and weight (the power
// is taken by the caller, only if some lane needs it). kPoint: L = p − Q per lane, else the
// light's direction, normalised once (the same operations, so the same value, as per lane).
// kBlinn: some lane's material is Blinn; without one, the half-vector cosine is not computed
// (it would be multiplied by 0). Returns nonzero when some lane must be handed back to the
// exact law. Inlined into each SIMD clone of shadePacket (a call would lose the clone's ISA).
template <bool kPoint, bool kBlinn>
[[gnu::always_inline]] inline int32_t lightLanes(PacketLanes& S, const PreparedScene::Light& light) {
  const float Cr = light.C.x, Cg = light.C.y, Cb = light.C.z;
  float dlx = 0.0f, dly = 0.0f, dlz = 0.0f;
  bool dir_ok = true;
  if (!kPoint) {
    const float len2 = light.p.x * light.p.x + light.p.y * light.p.y + light.p.z * light.p.z;
    dir_ok = (len2 > 0.0f) & (len2 < FLT_MAX);
    const float inv = 1.0f / std::sqrt(dir_ok ? len2 : 1.0f);
    dlx = light.p.x * inv, dly = light.p.y * inv, dlz = light.p.z * inv;
  }
  int32_t any_back = 0;
  for (int k = 0; k < kPacket; ++k) {
    float lx = dlx, ly = dly, lz = dlz;
    bool len_ok = dir_ok;
    if (kPoint) {
      const float Lx = light.p.x - S.qx[k], Ly = light.p.y - S.qy[k], Lz = light.p.z - S.qz[k];
      const float len2 = Lx * Lx + Ly * Ly + Lz * Lz;
      len_ok = (len2 > 0.0f) & (len2 < FLT_MAX);  // & and |: no short-circuit branches
      const float inv = 1.0f / std::sqrt(len_ok ? len2 : 1.0f);
      lx = Lx * inv, ly = Ly * inv, lz = Lz * inv;
    }
    const float vx = S.vx[k], vy = S.vy[k], vz = S.vz[k];
    const float NL = S.nx[k] * lx + S.ny[k] * ly + S.nz[k] * lz;
    const float NV = S.nx[k] * vx + S.ny[k] * vy + S.nz[k] * vz;
    const float c_phong = 2.0f * NL * NV - (lx * vx + ly * vy + lz * vz);
    float c = std::min(c_phong, 1.0f);
    bool blinn_bad = false;
    if (kBlinn) {
      const float hx = lx + vx, hy = ly + vy, hz = lz + vz;
      const float hl2 = hx * hx + hy * hy + hz * hz;
      const float c_blinn = (NL + NV) / std::sqrt(std::max(hl2, 1e-30f));
      // Selections as multiplications by 0/1 where an operand is costly: GCC would otherwise
      // compute it under a branch, which stops vectorisation at AVX2/AVX-512 widths.
      c = std::min(S.blinn[k] * c_blinn + (1.0f - S.blinn[k]) * c_phong, 1.0f);
      blinn_bad = (S.blinn[k] != 0.0f) & (hl2 < 1e-4f);
    }
    const bool on = S.on[k] != 0.0f;
    const bool back = on & (!len_ok | (std::abs(NL) < 1e-4f) | blinn_bad);
    const bool lit = on & !back & (NL > 0.0f);
    const float nl = std::min(NL, 1.0f);
    const float r = std::min(nl * S.isoft[k], 1.0f);
    const float sf = nl < S.soft[k] ? r * (2.0f - r) : 1.0f;
    const float mlit = lit ? 1.0f : 0.0f;
    const float wd = nl * mlit;
    S.dr[k] += wd * Cr, S.dg[k] += wd * Cg, S.db[k] += wd * Cb;
    S.base[k] = S.kin[k] * c * sf;
    S.wspec[k] = S.kout[k] * (mlit * (c > 0.0f ? 1.0f : 0.0f));
    S.hand_back[k] = back ? 1 : 0;
    any_back |= S.hand_back[k];
  }
  return any_back;
}

}  // namespace

P3DS_SIMD_CLONES int shadePacket(const PreparedScene& P, glm::vec3 o, const float* __restrict dx,
                                 const float* __restrict dy, const float* __restrict dz, int np,
                                 const PacketHits& __restrict ph, bool* __restrict done, float* __restrict cr,
                                 float* __restrict cg, float* __restrict cb, ThreadStats& ts) {
  PacketLanes S;
  alignas(64) float k0r[kPacket], k0g[kPacket], k0b[kPacket], kdr[kPacket], kdg[kPacket], kdb[kPacket];
  alignas(64) float ksr[kPacket], ksg[kPacket], ksb[kPacket];
  const float* __restrict t = ph.t;
  const int32_t* __restrict index = ph.index;
  const int32_t* __restrict kind = ph.kind;
  const int nmat = static_cast<int>(P.mats.size());
  // A material slot that is not one of the scene's gives the default material (index −1).
  auto slot = [nmat](int m) { return (m >= 0 && m < nmat) ? m : -1; };
  int shaded = 0;
  for (int k = 0; k < kPacket; ++k) {
    const bool use = (k < np) & (index[k] >= 0) & (kind[k] != kLaneMesh);
    S.on[k] = use ? 1.0f : 0.0f;
    shaded += use ? 1 : 0;
    S.nx[k] = 0.0f, S.ny[k] = 0.0f, S.nz[k] = 1.0f;
    S.qx[k] = 0.0f, S.qy[k] = 0.0f, S.qz[k] = 0.0f;
    S.mi[k] = -1;
  }
  for (size_t i = 0; i < P.spheres.size(); ++i) {
    const SphereGeom& g = P.spheres[i];
    const glm::vec3 f = o - g.center;
    const int32_t id = static_cast<int32_t>(i), m = slot(P.sphere_mat[i]);
    for (int k = 0; k < kPacket; ++k) {
      const bool sel = (S.on[k] != 0.0f) & (kind[k] == kLaneSphere) & (index[k] == id);
      // local = (o − c) + t·d; Q = c + local; N = normalize(local).
      const float lx = f.x + t[k] * dx[k], ly = f.y + t[k] * dy[k], lz = f.z + t[k] * dz[k];
      const float inv = 1.0f / std::sqrt(lx * lx + ly * ly + lz * lz);
      S.nx[k] = sel ? lx * inv : S.nx[k], S.ny[k] = sel ? ly * inv : S.ny[k],
      S.nz[k] = sel ? lz * inv : S.nz[k];
      S.qx[k] = sel ? g.center.x + lx : S.qx[k], S.qy[k] = sel ? g.center.y + ly : S.qy[k];
      S.qz[k] = sel ? g.center.z + lz : S.qz[k];
      S.mi[k] = sel ? m : S.mi[k];
    }
  }
  for (size_t i = 0; i < P.boxes.size(); ++i) {
    const BoxGeom& g = P.boxes[i];
    const glm::vec3 ol = g.Rt * (o - g.center);
    const glm::mat3& Rt = g.Rt;
    const glm::mat3& R = g.R;
    const int32_t id = static_cast<int32_t>(i), m = slot(P.box_mat[i]);
    for (int k = 0; k < kPacket; ++k) {
      const bool sel = (S.on[k] != 0.0f) & (kind[k] == kLaneBox) & (index[k] == id);
      // local = Rt·(o − c) + t·(Rt·d)
      const float ldx = Rt[0][0] * dx[k] + Rt[1][0] * dy[k] + Rt[2][0] * dz[k];
      const float ldy = Rt[0][1] * dx[k] + Rt[1][1] * dy[k] + Rt[2][1] * dz[k];
      const float ldz = Rt[0][2] * dx[k] + Rt[1][2] * dy[k] + Rt[2][2] * dz[k];
      const float lx = ol.x + t[k] * ldx, ly = ol.y + t[k] * ldy, lz = ol.z + t[k] * ldz;
      // The face: the axis where |local| / half is largest (the first of equals).
      const float r0 = std::abs(lx) / g.half.x, r1 = std::abs(ly) / g.half.y, r2 = std::abs(lz) / g.half.z;
      float best = -1.0f;
      int32_t axis = 0;
      axis = r0 > best ? 0 : axis, best = r0 > best ? r0 : best;
      axis = r1 > best ? 1 : axis, best = r1 > best ? r1 : best;
      axis = r2 > best ? 2 : axis;
      const float la = axis == 0 ? lx : (axis == 1 ? ly : lz);
      const float sign = la >= 0.0f ? 1.0f : -1.0f;
      const float ex = axis == 0 ? sign : 0.0f, ey = axis == 1 ? sign : 0.0f, ez = axis == 2 ? sign : 0.0f;
      // Q = c + R·local; N = R·(sign · e_axis)
      const float Qx = g.center.x + (R[0][0] * lx + R[1][0] * ly + R[2][0] * lz);
      const float Qy = g.center.y + (R[0][1] * lx + R[1][1] * ly + R[2][1] * lz);
      const float Qz = g.center.z + (R[0][2] * lx + R[1][2] * ly + R[2][2] * lz);
      const float Nx = R[0][0] * ex + R[1][0] * ey + R[2][0] * ez;
      const float Ny = R[0][1] * ex + R[1][1] * ey + R[2][1] * ez;
      const float Nz = R[0][2] * ex + R[1][2] * ey + R[2][2] * ez;
      S.nx[k] = sel ? Nx : S.nx[k], S.ny[k] = sel ? Ny : S.ny[k], S.nz[k] = sel ? Nz : S.nz[k];
      S.qx[k] = sel ? Qx : S.qx[k], S.qy[k] = sel ? Qy : S.qy[k], S.qz[k] = sel ? Qz : S.qz[k];
      S.mi[k] = sel ? m : S.mi[k];
    }
  }
  for (int k = 0; k < kPacket; ++k) {
    // Face the viewer (both sides are shaded, as in shadeHit).
    const bool use = S.on[k] != 0.0f;
    const bool flip = use & (S.nx[k] * dx[k] + S.ny[k] * dy[k] + S.nz[k] * dz[k] > 0.0f);
    S.nx[k] = flip ? -S.nx[k] : S.nx[k], S.ny[k] = flip ? -S.ny[k] : S.ny[k],
    S.nz[k] = flip ? -S.nz[k] : S.nz[k];
    S.vx[k] = use ? -dx[k] : 0.0f, S.vy[k] = use ? -dy[k] : 0.0f, S.vz[k] = use ? -dz[k] : 1.0f;
    S.dr[k] = S.dg[k] = S.db[k] = S.sr[k] = S.sg[k] = S.sb[k] = 0.0f;
  }
  // The lanes' lobe and pixel constants (a gather from the materials).
  float any_blinn = 0.0f;
  for (int k = 0; k < kPacket; ++k) {
    const MaterialRuntime& mr = S.mi[k] >= 0 ? P.mats[static_cast<size_t>(S.mi[k])] : P.default_mat;
    const FastMaterial& fm = mr.fm;
    S.n[k] = fm.n, S.kin[k] = fm.kin, S.kout[k] = fm.kout;
    S.soft[k] = fm.soften, S.isoft[k] = fm.inv_soften, S.blinn[k] = fm.blinn ? 1.0f : 0.0f;
    any_blinn = std::max(any_blinn, S.blinn[k] * S.on[k]);
    const UntexturedTerms& f = mr.terms;
    k0r[k] = f.K0.x, k0g[k] = f.K0.y, k0b[k] = f.K0.z;
    kdr[k] = f.Kd.x, kdg[k] = f.Kd.y, kdb[k] = f.Kd.z;
    ksr[k] = f.Ks.x, ksg[k] = f.Ks.y, ksb[k] = f.Ks.z;
  }
  ts.shaded += static_cast<uint64_t>(shaded);
  if (P.light_loop) {
    for (size_t j = 0; j < P.lights.size(); ++j) {
      const PreparedScene::Light& light = P.lights[j];
      const int32_t any_back =
          light.point
              ? (any_blinn != 0.0f ? lightLanes<true, true>(S, light) : lightLanes<true, false>(S, light))
              : (any_blinn != 0.0f ? lightLanes<false, true>(S, light) : lightLanes<false, false>(S, light));
      const float Cr = light.C.x, Cg = light.C.y, Cb = light.C.z;
      // Skipped when no lane has a lit highlight: level 0 (kout 0), the specular term not
      // asked, or the light behind every surface of the packet.
      float any = 0.0f;
      for (int k = 0; k < kPacket; ++k) any = std::max(any, S.wspec[k]);
      if (any > 0.0f) {
        for (int k = 0; k < kPacket; ++k) {
          const float ws = S.wspec[k] * safePowPoly(S.base[k], S.n[k]);
          S.sr[k] += ws * Cr, S.sg[k] += ws * Cg, S.sb[k] += ws * Cb;
        }
      }
      // The lanes handed back for this light: the exact law (model/shading.h).
      for (int k = 0; any_back != 0 && k < kPacket; ++k) {
        if (!S.hand_back[k]) continue;
        const glm::vec3 N(S.nx[k], S.ny[k], S.nz[k]), V(S.vx[k], S.vy[k], S.vz[k]);
        const glm::vec3 L = light.point ? light.p - glm::vec3(S.qx[k], S.qy[k], S.qz[k]) : light.p;
        LightAccum acc;
        const MaterialRuntime& mr = S.mi[k] >= 0 ? P.mats[static_cast<size_t>(S.mi[k])] : P.default_mat;
        accumulateLight(mr.pm, makeShadingPoint(N, V), L, light.C, acc);
        S.dr[k] += acc.diffuse.x, S.dg[k] += acc.diffuse.y, S.db[k] += acc.diffuse.z;
        S.sr[k] += acc.specular.x, S.sg[k] += acc.specular.y, S.sb[k] += acc.specular.z;
        ts.rejected += acc.rejected;
      }
    }
  }
  // The pixel: (K0 + Kd·D) + Ks·S with the material's UntexturedTerms.
  for (int k = 0; k < kPacket; ++k) {
    done[k] = S.on[k] != 0.0f;
    cr[k] = (k0r[k] + kdr[k] * S.dr[k]) + ksr[k] * S.sr[k];
    cg[k] = (k0g[k] + kdg[k] * S.dg[k]) + ksg[k] * S.sg[k];
    cb[k] = (k0b[k] + kdb[k] * S.db[k]) + ksb[k] * S.sb[k];
  }
  return shaded;
}

}  // namespace p3ds::tracer
