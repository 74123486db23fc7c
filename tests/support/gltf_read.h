#pragma once
// A minimal glTF reader for the tests, independent of tinygltf and of the writer: JSON via
// nlohmann, GLB chunks by hand, accessors decoded from the buffer; the node hierarchy and its
// animation evaluated as the glTF 2.0 specification defines them (§3.5 nodes, §3.11 animations:
// LINEAR is lerp, slerp for rotations; before the first key the first value, after the last the
// last), so that a test can place every mesh instance of a written file at any time.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace p3ds::testgltf {

inline std::vector<uint8_t> slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + p.string());
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
}

struct Gltf {
  nlohmann::json doc;
  std::vector<uint8_t> bin;

  // Floats of an accessor (VEC2/VEC3/SCALAR float), or indices as floats.
  std::vector<double> accessor(int index) const {
    const auto& a = doc["accessors"][static_cast<size_t>(index)];
    const auto& v = doc["bufferViews"][a["bufferView"].get<size_t>()];
    size_t off = v.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
    size_t comps = a["type"] == "VEC3" ? 3 : a["type"] == "VEC2" ? 2 : a["type"] == "VEC4" ? 4 : 1;
    size_t n = a["count"].get<size_t>() * comps;
    int ct = a["componentType"].get<int>();
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) {
      if (ct == 5126) {
        float f;
        std::memcpy(&f, &bin.at(off + i * 4), 4);
        out[i] = f;
      } else if (ct == 5123) {
        uint16_t u;
        std::memcpy(&u, &bin.at(off + i * 2), 2);
        out[i] = u;
      } else if (ct == 5125) {
        uint32_t u;
        std::memcpy(&u, &bin.at(off + i * 4), 4);
        out[i] = u;
      } else {
        throw std::runtime_error("component type");
      }
    }
    return out;
  }
};

// A node's local matrix at time t: T · R · S from its own fields, each replaced by the animation's
// channel for it when `animation` ≥ 0 and has one.
inline glm::dmat4 localAt(const Gltf& g, size_t node, int animation, double t) {
  const auto& n = g.doc["nodes"][node];
  if (n.contains("matrix")) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n["matrix"][static_cast<size_t>(c * 4 + r)].get<double>();
    return m;
  }
  std::vector<double> tr{0, 0, 0}, rot{0, 0, 0, 1}, sc{1, 1, 1};
  if (n.contains("translation")) tr = n["translation"].get<std::vector<double>>();
  if (n.contains("rotation")) rot = n["rotation"].get<std::vector<double>>();
  if (n.contains("scale")) sc = n["scale"].get<std::vector<double>>();
  if (animation >= 0) {
    const auto& a = g.doc["animations"][static_cast<size_t>(animation)];
    for (const auto& ch : a["channels"]) {
      if (ch["target"].value("node", -1) != static_cast<int>(node)) continue;
      const auto& smp = a["samplers"][ch["sampler"].get<size_t>()];
      const std::vector<double> times = g.accessor(smp["input"].get<int>());
      const std::vector<double> values = g.accessor(smp["output"].get<int>());
      const std::string path = ch["target"]["path"];
      const size_t comps = path == "rotation" ? 4 : 3;
      size_t k = 0;
      while (k + 1 < times.size() && times[k + 1] <= t) ++k;
      const size_t k1 = std::min(k + 1, times.size() - 1);
      double u = 0.0;
      if (k1 != k && t > times[k]) u = std::min(1.0, (t - times[k]) / (times[k1] - times[k]));
      std::vector<double> v(comps);
      if (comps == 4) {
        const glm::dquat q0(values[k * 4 + 3], values[k * 4], values[k * 4 + 1], values[k * 4 + 2]);
        const glm::dquat q1(values[k1 * 4 + 3], values[k1 * 4], values[k1 * 4 + 1], values[k1 * 4 + 2]);
        const glm::dquat q = glm::slerp(q0, q1, u);
        v = {q.x, q.y, q.z, q.w};
      } else {
        for (size_t c = 0; c < 3; ++c)
          v[c] = values[k * 3 + c] + u * (values[k1 * 3 + c] - values[k * 3 + c]);
      }
      (path == "translation" ? tr : path == "rotation" ? rot : sc) = v;
    }
  }
  const glm::dquat q = glm::normalize(glm::dquat(rot[3], rot[0], rot[1], rot[2]));
  return glm::translate(glm::dmat4(1.0), glm::dvec3(tr[0], tr[1], tr[2])) * glm::mat4_cast(q) *
         glm::scale(glm::dmat4(1.0), glm::dvec3(sc[0], sc[1], sc[2]));
}

// World matrices of every node of the default scene at time t (nodes outside it: identity).
inline std::vector<glm::dmat4> worldAt(const Gltf& g, double t, int animation = 0) {
  const size_t n = g.doc.contains("nodes") ? g.doc["nodes"].size() : 0;
  if (!g.doc.contains("animations") || animation >= static_cast<int>(g.doc["animations"].size()))
    animation = -1;
  std::vector<glm::dmat4> world(n, glm::dmat4(1.0));
  std::vector<std::pair<size_t, glm::dmat4>> stack;
  if (g.doc.contains("scenes"))
    for (const auto& r : g.doc["scenes"][g.doc.value("scene", 0)]["nodes"])
      stack.push_back({r.get<size_t>(), glm::dmat4(1.0)});
  while (!stack.empty()) {
    auto [i, parent] = stack.back();
    stack.pop_back();
    world[i] = parent * localAt(g, i, animation, t);
    if (g.doc["nodes"][i].contains("children"))
      for (const auto& c : g.doc["nodes"][i]["children"]) stack.push_back({c.get<size_t>(), world[i]});
  }
  return world;
}

// One mesh instance: a node that draws a mesh, and the box of the points its triangles use
// under the node's world matrix.
struct InstanceBox {
  size_t node = 0;
  std::string name;
  glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
};

// The instance boxes at time t, in node order. `to_z_up`: report them in the .3ds' Z-up frame
// ((x, y, z) → (x, −z, y), the inverse of the writer's Y-up turn).
inline std::vector<InstanceBox> instanceBoxes(const Gltf& g, double t, bool to_z_up) {
  std::vector<InstanceBox> out;
  const std::vector<glm::dmat4> world = worldAt(g, t);
  std::map<int, std::vector<double>> positions;  // accessor → floats
  for (size_t i = 0; i < world.size(); ++i) {
    const auto& n = g.doc["nodes"][i];
    if (!n.contains("mesh")) continue;
    InstanceBox b;
    b.node = i;
    b.name = n.value("name", "");
    for (const auto& prim : g.doc["meshes"][n["mesh"].get<size_t>()]["primitives"]) {
      const int pa = prim["attributes"]["POSITION"].get<int>();
      if (!positions.count(pa)) positions[pa] = g.accessor(pa);
      const std::vector<double>& p = positions[pa];
      const std::vector<double> idx = g.accessor(prim["indices"].get<int>());
      for (double id : idx) {
        const size_t v = static_cast<size_t>(id);
        glm::dvec3 q(world[i] * glm::dvec4(p[v * 3], p[v * 3 + 1], p[v * 3 + 2], 1.0));
        if (to_z_up) q = glm::dvec3(q.x, -q.z, q.y);
        b.lo = glm::min(b.lo, q);
        b.hi = glm::max(b.hi, q);
      }
    }
    out.push_back(b);
  }
  return out;
}

inline Gltf load(const std::filesystem::path& p) {
  Gltf g;
  std::vector<uint8_t> b = slurp(p);
  if (b.size() >= 12 && std::memcmp(b.data(), "glTF", 4) == 0) {
    uint32_t jlen;
    std::memcpy(&jlen, &b[12], 4);
    g.doc = nlohmann::json::parse(b.begin() + 20, b.begin() + 20 + jlen);
    size_t o = 20 + jlen;
    if (o + 8 <= b.size()) {
      uint32_t blen;
      std::memcpy(&blen, &b[o], 4);
      g.bin.assign(b.begin() + static_cast<long>(o) + 8, b.begin() + static_cast<long>(o + 8 + blen));
    }
  } else {
    g.doc = nlohmann::json::parse(b);
    if (g.doc.contains("buffers"))
      g.bin = slurp(p.parent_path() / g.doc["buffers"][0]["uri"].get<std::string>());
  }
  return g;
}

}  // namespace p3ds::testgltf
