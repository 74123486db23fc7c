// raw::Keyframer → Scene::nodes (contract in scene/from3ds.h; the rules and their evidence in
// docs/MODEL.md §13.5).
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <map>
#include <string>

#include "scene/from3ds.h"
#include "scene/instances.h"

namespace p3ds {
namespace {

constexpr uint16_t AMBIENT_NODE_TAG = 0xB001, OBJECT_NODE_TAG = 0xB002, CAMERA_NODE_TAG = 0xB003,
                   TARGET_NODE_TAG = 0xB004, LIGHT_NODE_TAG = 0xB005, L_TARGET_NODE_TAG = 0xB006,
                   SPOTLIGHT_NODE_TAG = 0xB007;
constexpr uint16_t kRoot = 0xFFFF;

bool finite(float v) { return std::isfinite(v); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const raw::RotationValue& v) { return finite(v.angle) && finite(v.axis); }

bool finiteHeader(const raw::KeyHeader& h) {
  for (const auto* f : {&h.tension, &h.continuity, &h.bias, &h.ease_to, &h.ease_from}) {
    if (*f && !std::isfinite(**f)) return false;
  }
  return true;
}

KeySpline splineOf(const raw::KeyHeader& h) {
  KeySpline s;
  s.frame = h.frame;
  s.tension = double(h.tension.value_or(0.0f));
  s.continuity = double(h.continuity.value_or(0.0f));
  s.bias = double(h.bias.value_or(0.0f));
  s.ease_to = double(h.ease_to.value_or(0.0f));
  s.ease_from = double(h.ease_from.value_or(0.0f));
  return s;
}

// The keys of a raw track whose values and parameters are finite; the others are dropped with
// one warning per track.
template <class V, class Out, class Convert>
void copyKeys(const raw::Track<V>& t, Out& out, Convert&& convert, const std::string& where,
              Diagnostics& diag) {
  out.mode = trackModeFromFlags(t.flags);
  size_t dropped = 0;
  for (const raw::TrackKey<V>& k : t.keys) {
    if (!finite(k.value) || !finiteHeader(k.header)) {
      ++dropped;
      continue;
    }
    out.keys.push_back(convert(k));
  }
  if (dropped) diag.warn(where, std::to_string(dropped) + " key(s) with non-finite values dropped");
}

VectorTrack vectorTrack(const raw::Track<glm::vec3>& t, const std::string& where, Diagnostics& diag) {
  VectorTrack out;
  copyKeys(
      t, out,
      [](const raw::TrackKey<glm::vec3>& k) {
        return VectorKey{splineOf(k.header), glm::dvec3(k.value)};
      },
      where, diag);
  return out;
}

ScalarTrack scalarTrack(const raw::Track<float>& t, const std::string& where, Diagnostics& diag) {
  ScalarTrack out;
  copyKeys(
      t, out,
      [](const raw::TrackKey<float>& k) {
        return ScalarKey{splineOf(k.header), double(k.value)};
      },
      where, diag);
  return out;
}

RotationTrack rotationTrack(const raw::Track<raw::RotationValue>& t, const std::string& where,
                            Diagnostics& diag) {
  RotationTrack out;
  size_t zero_axes = 0;
  copyKeys(
      t, out,
      [&](const raw::TrackKey<raw::RotationValue>& k) {
        RotationKey r;
        r.spline = splineOf(k.header);
        r.angle = double(k.value.angle);
        r.axis = glm::dvec3(k.value.axis);
        if (glm::length(r.axis) < 1e-8 && r.angle != 0.0) ++zero_axes;
        return r;
      },
      where, diag);
  if (zero_axes)
    diag.info(where, std::to_string(zero_axes) + " rotation key(s) with a zero-length axis: no rotation");
  return out;
}

std::string tagName(uint16_t tag) {
  switch (tag) {
    case AMBIENT_NODE_TAG:
      return "AMBIENT_NODE_TAG";
    case OBJECT_NODE_TAG:
      return "OBJECT_NODE_TAG";
    case CAMERA_NODE_TAG:
      return "CAMERA_NODE_TAG";
    case TARGET_NODE_TAG:
      return "TARGET_NODE_TAG";
    case LIGHT_NODE_TAG:
      return "LIGHT_NODE_TAG";
    case L_TARGET_NODE_TAG:
      return "L_TARGET_NODE_TAG";
    default:
      return "SPOTLIGHT_NODE_TAG";
  }
}

// A rotation key (3DS sign: angleAxis(−angle, axis)) for an absolute rotation q.
RotationKey keyFor(const glm::dquat& q) {
  RotationKey k;
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-12) {
    k.angle = 0.0;
    k.axis = glm::dvec3(0, 0, 1);
    return k;
  }
  k.angle = -2.0 * std::atan2(s, q.w);
  k.axis = v / s;
  return k;
}

}  // namespace

void nodesFrom3ds(const raw::File& file, Scene& scene, Diagnostics& diag) {
  if (!file.kfdata) return;
  const raw::Keyframer& kf = *file.kfdata;
  if (kf.segment) {
    scene.first_frame = (*kf.segment)[0];
    scene.last_frame = std::max((*kf.segment)[0], (*kf.segment)[1]);
  }
  std::map<std::string, int> mesh_by_name;
  for (size_t i = 0; i < scene.meshes.size(); ++i)
    mesh_by_name.emplace(scene.meshes[i].name, static_cast<int>(i));

  // 1. The nodes that can be used, with their ids (NODE_ID, or the node's index in the file).
  struct Pending {
    const raw::KeyframerNode* raw;
    int id;
    std::string where;
  };
  std::vector<Pending> pending;
  std::map<int, size_t> by_id;
  for (size_t i = 0; i < kf.nodes.size(); ++i) {
    const raw::KeyframerNode& n = kf.nodes[i];
    const std::string where = "KFDATA/" + tagName(n.tag) + "[" + std::to_string(i) + "]";
    if (n.tag == AMBIENT_NODE_TAG) continue;  // the ambient colour track: not a place in the scene
    if (!n.header) {
      diag.warn(where, "node without a NODE_HDR; skipped");
      continue;
    }
    const int id = n.node_id ? int(*n.node_id) : int(i);
    if (by_id.count(id)) {
      diag.warn(where,
                "node id " + std::to_string(id) + " is used by an earlier node; this one cannot be a parent");
    } else {
      by_id.emplace(id, pending.size());
    }
    pending.push_back({&n, id, where + " '" + n.header->name + "'"});
  }

  // 2. Parents: an id naming no node, the node itself, or a loop makes the node a root.
  std::vector<int> parent(pending.size(), -1);
  for (size_t i = 0; i < pending.size(); ++i) {
    const uint16_t p = pending[i].raw->header->parent;
    if (p == kRoot) continue;
    const auto it = by_id.find(int(p));
    if (it == by_id.end()) {
      diag.warn(pending[i].where, "parent id " + std::to_string(p) + " names no node; made a root");
    } else if (it->second == i) {
      diag.warn(pending[i].where, "node is its own parent; made a root");
    } else {
      parent[i] = static_cast<int>(it->second);
    }
  }
  for (size_t i = 0; i < pending.size(); ++i) {
    // Walk up at most n steps: meeting i again is a loop, broken at i.
    int j = parent[i];
    for (size_t steps = 0; j >= 0 && steps <= pending.size(); ++steps) {
      if (static_cast<size_t>(j) == i) {
        diag.warn(pending[i].where, "parent chain loops back to this node; made a root");
        parent[i] = -1;
        break;
      }
      j = parent[static_cast<size_t>(j)];
    }
  }

  // 3. Parents first (depth first from the roots, file order among siblings).
  std::vector<std::vector<size_t>> children(pending.size());
  std::vector<size_t> order;
  for (size_t i = 0; i < pending.size(); ++i) {
    if (parent[i] >= 0) children[static_cast<size_t>(parent[i])].push_back(i);
  }
  std::vector<size_t> stack;
  for (size_t r = pending.size(); r-- > 0;) {
    if (parent[r] < 0) stack.push_back(r);
  }
  while (!stack.empty()) {
    const size_t i = stack.back();
    stack.pop_back();
    order.push_back(i);
    for (size_t c = children[i].size(); c-- > 0;) stack.push_back(children[i][c]);
  }
  std::vector<int> scene_index(pending.size(), -1);
  for (size_t k = 0; k < order.size(); ++k) scene_index[order[k]] = static_cast<int>(k);

  // 4. The canonical nodes.
  std::vector<char> instanced(scene.meshes.size(), 0);
  for (size_t i : order) {
    const raw::KeyframerNode& n = *pending[i].raw;
    const std::string& where = pending[i].where;
    SceneNode sn;
    sn.parent = parent[i] >= 0 ? scene_index[static_cast<size_t>(parent[i])] : -1;
    const std::string& name = n.header->name;
    const std::string instance = n.instance_name.value_or("");
    switch (n.tag) {
      case OBJECT_NODE_TAG:
        if (name == "$$$DUMMY") {
          sn.kind = SceneNode::Kind::Group;
          sn.name = instance.empty() ? name : instance;
        } else {
          const auto m = mesh_by_name.find(name);
          if (m != mesh_by_name.end()) {
            sn.kind = SceneNode::Kind::Mesh;
            sn.mesh = m->second;
            instanced[static_cast<size_t>(m->second)] = 1;
          } else {
            sn.kind = SceneNode::Kind::Group;
            diag.info(where, "object node names no mesh; kept as a group");
          }
          sn.name = instance.empty() ? name : name + "." + instance;
        }
        break;
      case CAMERA_NODE_TAG:
        sn.kind = SceneNode::Kind::Camera, sn.name = name;
        break;
      case TARGET_NODE_TAG:
        sn.kind = SceneNode::Kind::CameraTarget, sn.name = name + ".target";
        break;
      case LIGHT_NODE_TAG:
      case SPOTLIGHT_NODE_TAG:
        sn.kind = SceneNode::Kind::Light, sn.name = name;
        break;
      default:
        sn.kind = SceneNode::Kind::LightTarget, sn.name = name + ".target";
        break;
    }
    if (n.pivot) {
      if (finite(*n.pivot))
        sn.pivot = glm::dvec3(*n.pivot);
      else
        diag.warn(where, "non-finite PIVOT; 0 used");
    }
    if (n.position) sn.tracks.position = vectorTrack(*n.position, where + "/POS_TRACK_TAG", diag);
    const bool moves = sn.kind == SceneNode::Kind::Mesh || sn.kind == SceneNode::Kind::Group;
    if (moves && n.rotation) sn.tracks.rotation = rotationTrack(*n.rotation, where + "/ROT_TRACK_TAG", diag);
    if (moves && n.scale) sn.tracks.scale = vectorTrack(*n.scale, where + "/SCL_TRACK_TAG", diag);
    if (sn.kind == SceneNode::Kind::Camera) {
      if (n.roll) sn.roll = scalarTrack(*n.roll, where + "/ROLL_TRACK_TAG", diag);
      // The field of view stays the camera's lens (the track's degrees follow 3ds Max's aperture,
      // not the lens conversion of from3ds.h): a track that changes it is reported.
      if (n.fov && n.fov->keys.size() > 1)
        diag.info(where, "FOV_TRACK_TAG is not evaluated (the camera's lens is used)");
    }
    if (n.morph && !n.morph->keys.empty()) diag.info(where, "MORPH_TRACK_TAG is not evaluated (kept raw)");
    if (n.hide && !n.hide->keys.empty()) diag.info(where, "HIDE_TRACK_TAG is not evaluated (kept raw)");
    scene.nodes.push_back(std::move(sn));
  }

  // 5. Incomplete keyframers (docs/MODEL.md §13.5): a mesh node without rotation and scale keys
  // takes its rotation and scale from its MESH_MATRIX, and its position too when it has none, so
  // that it draws its mesh where the points are stored.
  std::vector<glm::dmat4> world_first(scene.nodes.size());  // world matrices at the first frame
  for (size_t k = 0; k < scene.nodes.size(); ++k) {
    SceneNode& sn = scene.nodes[k];
    const glm::dmat4 parent_world =
        sn.parent >= 0 ? world_first[static_cast<size_t>(sn.parent)] : glm::dmat4(1.0);
    if (sn.kind == SceneNode::Kind::Mesh && sn.tracks.rotation.keys.empty() && sn.tracks.scale.keys.empty() &&
        scene.meshes[static_cast<size_t>(sn.mesh)].matrix) {
      const glm::dmat4 mm = meshMatrixFrom3ds(*scene.meshes[static_cast<size_t>(sn.mesh)].matrix);
      const glm::dmat4 local = glm::inverse(parent_world) * mm;
      glm::dquat r;
      glm::dvec3 s;
      if (invertMeshMatrix(mm) && rotationScale(glm::dmat3(local), r, s)) {
        RotationKey rk = keyFor(r);
        rk.spline.frame = scene.first_frame;
        sn.tracks.rotation.keys = {rk};
        sn.tracks.scale.keys = {VectorKey{KeySpline{scene.first_frame}, s}};
        if (sn.tracks.position.keys.empty()) {
          const glm::dvec3 pos = glm::dvec3(local[3]) + glm::dmat3(local) * sn.pivot;
          sn.tracks.position.keys = {VectorKey{KeySpline{scene.first_frame}, pos}};
        }
        diag.info(
            "KFDATA node '" + sn.name + "'",
            "no rotation or scale track: rotation and scale taken from MESH_MATRIX (docs/MODEL.md §13.5)");
      }
    }
    world_first[k] = parent_world * nodeLocalMatrix(sn, scene.first_frame);
  }

  // 6. A mesh no node draws, in a file whose keyframer places others: drawn as stored.
  bool any_mesh_node = false;
  for (const SceneNode& sn : scene.nodes) any_mesh_node = any_mesh_node || sn.kind == SceneNode::Kind::Mesh;
  if (!any_mesh_node) return;
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    if (instanced[m]) continue;
    SceneNode sn;
    sn.kind = SceneNode::Kind::Mesh;
    sn.mesh = static_cast<int>(m);
    sn.name = scene.meshes[m].name;
    if (scene.meshes[m].matrix) {
      // P = T(origin) · L · MESH_MATRIX⁻¹ = identity: the node carries the matrix itself.
      const glm::dmat4 mm = meshMatrixFrom3ds(*scene.meshes[m].matrix);
      glm::dquat r;
      glm::dvec3 s;
      if (invertMeshMatrix(mm) && rotationScale(glm::dmat3(mm), r, s)) {
        sn.tracks.position.keys = {VectorKey{KeySpline{scene.first_frame}, glm::dvec3(mm[3])}};
        RotationKey rk = keyFor(r);
        rk.spline.frame = scene.first_frame;
        sn.tracks.rotation.keys = {rk};
        sn.tracks.scale.keys = {VectorKey{KeySpline{scene.first_frame}, s}};
      }
    }
    diag.info("NAMED_OBJECT '" + sn.name + "'",
              "mesh has no keyframer node; drawn where its points are stored");
    scene.nodes.push_back(std::move(sn));
  }
}

}  // namespace p3ds
