// The scene's lights as KHR_lights_punctual lights (docs/GLTF.md §7): an omni light is a "point"
// light, a spot a "spot" light whose cones are half the 3ds hotspot and falloff angles.
//
// 3ds Max's lights do not fall off with distance (model/shading.h), glTF's punctual lights fall
// off as 1/d². The intensity is chosen so that the two agree at the centre of the scene's box, at
// distance d from the light: a viewer's Lambert term is base/π · I/d² · cos, 3ds Max's is
// Dl · Dm · cos in display values, ≈ lin(Dl) · lin(Dm) · cos in linear ones; so with m the largest
// channel of colour × multiplier, color = lin(colour × multiplier / m) and I = π d² lin(m) (lin:
// the sRGB decoding, continued above 1). The exact 3ds colour rides in the light's extras
// (`color_3ds`, with `reference_distance` d) for a reader that wants 3ds Max's light back.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>

#include "core/srgb.h"
#include "gltf/builder.h"
#include "gltf/poses.h"
#include "model/gltf_brdf.h"

namespace p3ds::gltf {

int Builder::addLightObject(size_t i) {
  const LightDesc& L = scene_.lights[i];
  // The reference distance: from the light's stored position to the centre of the points' box.
  const PointsBox& box = pointsBox();
  double d = box.empty() ? 1.0 : glm::length(0.5 * (box.lo + box.hi) - glm::dvec3(L.position));
  if (!(d > 0.0) || !std::isfinite(d)) d = 1.0;

  tinygltf::Light gl;
  gl.name = utf8(L.name);
  const glm::vec3 c = glm::max(L.color, glm::vec3(0.0f));
  const LinearLight lin = linearLight(c);
  gl.color = {lin.color.r, lin.color.g, lin.color.b};
  gl.intensity = std::numbers::pi * d * d * lin.scale;
  if (!std::isfinite(gl.intensity)) gl.intensity = static_cast<double>(std::numeric_limits<float>::max());
  gl.type = "point";
  if (L.spot) {
    // glTF: 0 ≤ inner < outer ≤ π/2, half angles in radians.
    constexpr double kMinCone = 1e-4;
    const double deg = std::numbers::pi / 180.0;
    const double outer =
        std::clamp(0.5 * static_cast<double>(L.spot->falloff_deg) * deg, kMinCone, 0.5 * std::numbers::pi);
    const double inner =
        std::clamp(0.5 * static_cast<double>(L.spot->hotspot_deg) * deg, 0.0, outer - kMinCone);
    if (outer != 0.5 * static_cast<double>(L.spot->falloff_deg) * deg)
      diag_.warn("light '" + L.name + "'", "falloff " + std::to_string(L.spot->falloff_deg) +
                                               "° out of glTF's range (0°, 180°]: clamped");
    gl.type = "spot";
    gl.spot.outerConeAngle = outer;
    gl.spot.innerConeAngle = inner;
  }
  tinygltf::Value::Object ex;
  ex["color_3ds"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(static_cast<double>(c.r)),
                                                           tinygltf::Value(static_cast<double>(c.g)),
                                                           tinygltf::Value(static_cast<double>(c.b))});
  ex["reference_distance"] = tinygltf::Value(d);
  gl.extras = tinygltf::Value(std::move(ex));
  model_.lights.push_back(std::move(gl));
  return static_cast<int>(model_.lights.size() - 1);
}

void Builder::attachLight(tinygltf::Node& node, int light) {
  tinygltf::Value::Object ext;
  ext["light"] = tinygltf::Value(light);
  node.extensions["KHR_lights_punctual"] = tinygltf::Value(std::move(ext));
}

void Builder::addFreeLights(const ScenePoses* poses) {
  const Axes axes{scene_.up_axis == UpAxis::Z};
  for (size_t i = 0; i < scene_.lights.size(); ++i) {
    const LightDesc& L = scene_.lights[i];
    if (L.type != LightDesc::Type::Point || (poses && poses->lightOnNode(i))) continue;
    tinygltf::Node node;
    node.name = L.name.empty() ? "light" : utf8(L.name);
    const glm::dvec3 at = axes.point(glm::dvec3(L.position));
    node.translation = {at.x + 0.0, at.y + 0.0, at.z + 0.0};
    if (L.spot) {
      glm::dmat3 basis;
      const glm::dvec3 to = axes.point(glm::dvec3(L.spot->target));
      if (aimBasis(to - at, cameraUp(to - at, 0.0), basis)) {
        const glm::dquat q = glm::normalize(glm::quat_cast(basis));
        node.rotation = {q.x + 0.0, q.y + 0.0, q.z + 0.0, q.w + 0.0};
      }
    }
    attachLight(node, addLightObject(i));
    model_.nodes.push_back(std::move(node));
    root_nodes_.push_back(static_cast<int>(model_.nodes.size() - 1));
  }
}

}  // namespace p3ds::gltf
