#pragma once
// Scene nodes evaluated at a frame (docs/MODEL.md §13.4): each node's world matrix, each mesh
// instance's placement, and the static scene of one frame that the tracer renders.
#include <glm/mat4x4.hpp>
#include <vector>

#include "scene/scene.h"

namespace p3ds {

// A node's local matrix at `frame`: T·R·S for mesh and group nodes, T(pos) for cameras, lights
// and targets.
glm::dmat4 nodeLocalMatrix(const SceneNode& node, double frame);

// World matrices of Scene::nodes at `frame` (parents precede their children).
std::vector<glm::dmat4> nodeWorldMatrices(const Scene& scene, double frame);

// MESH_MATRIX⁻¹ of a mesh; identity when the matrix is absent, singular or not finite (its points
// are then taken as the object's own coordinates).
glm::dmat4 meshInverse(const TriMesh& mesh);

// node_world · T(−pivot) · MESH_MATRIX⁻¹: where a mesh node draws its mesh's stored points.
glm::dmat4 instancePlacementOf(const Scene& scene, size_t node, const std::vector<glm::dmat4>& world);

// The scene as drawn at `frame`: one mesh per mesh instance, its points and normals transformed
// by its placement (a mirroring placement reverses the triangles' order so that their front stays
// in front), objects pointing at them; spheres and boxes kept. A scene without nodes is returned
// as it is.
Scene sceneAtFrame(const Scene& scene, double frame);

}  // namespace p3ds
