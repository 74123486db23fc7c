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

// The up vector of a .3ds camera looking along `dir` (any length) with `roll_deg` about it: the
// world's +Z made perpendicular to dir (+Y when looking straight up or down), turned by the roll
// towards the camera's right.
glm::dvec3 cameraUp(const glm::dvec3& dir, double roll_deg);

// The scene's camera at `frame` where its keyframer nodes (`camera.name`, `camera.name.target`)
// put it, given the nodes' world matrices at that frame, with the camera node's roll track; the
// camera as stored when it has no such nodes (or eye and target coincide).
CameraDesc cameraAtFrame(const Scene& scene, const std::vector<glm::dmat4>& world, double frame);

// The scene as drawn at `frame`: one mesh per mesh instance, its points and normals transformed
// by its placement (a mirroring placement reverses the triangles' order so that their front stays
// in front), objects pointing at them; spheres and boxes kept; the camera and the lights moved by
// their nodes. A scene without nodes is returned as it is.
Scene sceneAtFrame(const Scene& scene, double frame);

}  // namespace p3ds
