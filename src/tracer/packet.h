#pragma once
// The packet path: kPacket camera rays of one origin intersected and shaded together in
// structure-of-arrays loops that the compiler vectorises, compiled for AVX-512, AVX2 and the
// baseline (tracer/simd.h). Each loop does the scalar path's arithmetic (nearest(),
// surfaceAt(), model/shading_fast.h) operation for operation, so a lane's value is the one
// the per-hit path gives.
#include <cstdint>
#include <glm/vec3.hpp>

#include "tracer/embree_accel.h"
#include "tracer/integrator.h"
#include "tracer/intersect.h"
#include "tracer/simd.h"

namespace p3ds::tracer {

constexpr int32_t kLaneSphere = 0, kLaneBox = 1, kLaneMesh = 2;

// The nearest hits of one packet, in structure-of-arrays form: what the vector loops of
// nearestPacket() and shadePacket() read and write. index < 0 is a miss.
struct PacketHits {
  alignas(64) float t[kPacket];
  alignas(64) int32_t index[kPacket];  // sphere / box / mesh index
  alignas(64) int32_t kind[kPacket];   // kLaneSphere, kLaneBox, kLaneMesh
  MeshHit mesh[kPacket];               // Embree's hit, for the lanes of kind kLaneMesh
};

// Nearest hits of up to kPacket rays sharing the origin o (a pixel's camera samples), with
// t_min = 0: the analytic primitives in structure-of-arrays loops the compiler vectorises
// (the same formulas as geometry.h), Embree per ray. All kPacket lanes are intersected (a
// fixed trip count vectorises at full width), so the callers give kPacket finite directions;
// lanes past n are not reported.
void nearestPacket(const PreparedScene& P, glm::vec3 o, const float* dx, const float* dy, const float* dz,
                   int n, PacketHits& ph);

// Lane k of a packet as the Hit that shadeHit() reads (a hit lane: ph.index[k] ≥ 0).
Hit laneHit(const PreparedScene& P, glm::vec3 o, const float* dx, const float* dy, const float* dz,
            const PacketHits& ph, int k);

// Shades the analytic hits of one packet (PreparedScene::packet holds): the normals, hit points and
// per-lane material constants are set up object by object in vector loops (a lane takes an
// object's values where it hit that object), and the light loop runs over the lanes in
// structure-of-arrays form with the branch-free power of model/shading_fast.h. The arithmetic
// is laneHit() + surfaceAt() + accumulateLightFast()'s, operation for operation, so a lane
// shades as the per-hit path would. Lanes that hit a mesh are left to shadeHit(). A light that
// a lane's fast path would hand back (N·L ≈ 0, Blinn with L ≈ −V) is evaluated for that lane by
// the exact accumulateLight(). Writes each shaded lane's colour to (cr, cg, cb)[k], sets
// done[k], and returns their count.
int shadePacket(const PreparedScene& P, glm::vec3 o, const float* dx, const float* dy, const float* dz,
                int np, const PacketHits& ph, bool* done, float* cr, float* cg, float* cb, ThreadStats& ts);

}  // namespace p3ds::tracer
