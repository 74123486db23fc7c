#pragma once
// Per-vertex lighting (Scene::shading = Shading::Vertex; Gouraud shading, as fixed-function
// OpenGL lit; docs/MODEL.md §17): the light sums of the law (model/shading.h LightAccum: Σ (N·L)·C
// and Σ lobe·C) evaluated once per render setup at every vertex of every mesh, and interpolated
// at a hit with its barycentric coordinates. The hit's material colours, level, opacity and
// texture maps then apply per pixel in finish(): for a material without maps this is the vertex
// colours interpolated (finish() is affine in the light sums with constant coefficients), with
// maps it is OpenGL's modulation of the interpolated lighting by the texture.
//
// At a vertex: its position P and its normal N as stored (a mesh without normals: the
// triangle's geometric normal, so each corner is its own vertex), the material of the
// triangle (a vertex shared by triangles of different materials is evaluated once per
// material), each light (L = light − P, or the directional light's direction), V = eye − P, and
// with a glossiness map the glossiness at the vertex's UV (finest mip level). The exact law
// (double, accumulateLight) is used. Shadows: with PreparedScene::shadows each light's visibility
// is tested once per vertex (a shadow ray from P, offset along N toward the light), so a
// shadow's edge is interpolated across the triangles like the lighting (OpenGL had no shadows).
// Each vertex also gets the sums for −N, used where the hit sees the side its normal points away
// from (a two-sided triangle's back, or a triangle whose normals point against its winding: the
// tracer turns the shading normal to the viewer). Materials on the glTF law are not lit per vertex (shadeHit
// shades them per pixel); their slots hold zeros.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "core/diag.h"
#include "model/shading.h"
#include "scene/scene.h"

namespace p3ds::tracer {

struct PreparedScene;

struct VertexSums {
  glm::vec3 diffuse{0.0f};   // Σ (N·L)·C over the lights that reach the vertex
  glm::vec3 specular{0.0f};  // Σ lobe·C, without the level (finish() applies the hit's)
};

struct MeshVertexLight {
  std::vector<uint32_t> corner_slot;  // 3 per triangle: the slot of each corner
  std::vector<VertexSums> front;      // per slot: with the normal as stored
  std::vector<VertexSums> back;       // per slot, with −N
};

struct VertexLighting {
  std::vector<MeshVertexLight> meshes;  // one per Scene::meshes entry
  bool empty() const { return meshes.empty(); }
};

// Fills `out` for every mesh of P.scene (P's meshes, lights, materials and shadows prepared).
// Non-finite inputs are skipped and reported as one warning in diag.
void buildVertexLighting(const PreparedScene& P, VertexLighting& out, Diagnostics& diag);

// The light sums at barycentrics (u, v) of triangle `tri` of mesh `mesh` (P = (1−u−v)·p0 +
// u·p1 + v·p2), from the back side's sums when `back`: (1−u−v)·s0 + u·s1 + v·s2.
LightAccum vertexLightAt(const VertexLighting& vl, unsigned mesh, unsigned tri, float u, float v, bool back);

// True when the shading normal N at barycentrics (u, v) of triangle `tri` faces away from the
// vertices' normals (their interpolation; without normals, (p1 − p0) × (p2 − p0)): the hit sees
// the triangle's back.
bool seesBack(const TriMesh& m, unsigned tri, float u, float v, glm::vec3 N);

}  // namespace p3ds::tracer
