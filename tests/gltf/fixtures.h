#pragma once
// .3ds fixtures for the glTF tests, built as raw::File and written with writer3ds. Each returns
// the raw file; writeFixtures() writes all of them (and the PNG they name) into a folder.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "reader/raw3ds.h"
#include "writer3ds/writer3ds.h"

namespace p3ds::fixtures {

inline raw::Material colorMaterial(const std::string& name, raw::Rgb8 diffuse) {
  raw::Material m;
  m.name = name;
  raw::ColorChunk c;
  c.color_24 = diffuse;
  m.ambient = c;
  m.diffuse = c;
  raw::ColorChunk s;
  s.color_24 = raw::Rgb8{229, 229, 229};
  m.specular = s;
  return m;
}

inline raw::File baseFile() {
  raw::File f;
  f.root_id = 0x4D4D;
  f.m3d_version = 3;
  f.mesh_version = 3;
  f.master_scale = 1.0f;
  return f;
}

inline raw::Object meshObject(const std::string& name, raw::Mesh m) {
  raw::Object o;
  o.name = name;
  o.mesh = std::move(m);
  return o;
}

// A unit quad in the z = 0 plane, two faces, material "red" (255, 0, 0), UVs 0..1.
inline raw::File quad() {
  raw::File f = baseFile();
  f.materials.push_back(colorMaterial("red", {255, 0, 0}));
  raw::Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.faces = {{0, 1, 2, 7}, {0, 2, 3, 7}};
  m.groups = {{"red", {0, 1}}};
  m.smoothing = {1, 1};
  f.objects.push_back(meshObject("quad", m));
  return f;
}

// The cube [−1,1]³, 8 points, 12 faces wound outward; smoothing 0 (faceted) or 1 (smooth).
inline raw::File cube(uint32_t smoothing) {
  raw::File f = baseFile();
  f.materials.push_back(colorMaterial("grey", {128, 128, 128}));
  raw::Mesh m;
  m.points = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
              {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const uint16_t q[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                            {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& s : q) {
    m.faces.push_back({s[0], s[1], s[2], 7});
    m.faces.push_back({s[0], s[2], s[3], 7});
  }
  m.smoothing.assign(12, smoothing);
  std::vector<uint16_t> all;
  for (uint16_t i = 0; i < 12; ++i) all.push_back(i);
  m.groups = {{"grey", all}};
  f.objects.push_back(meshObject(smoothing ? "cube_smooth" : "cube_flat", m));
  return f;
}

// One triangle at (1,2,3), (2,2,3), (1,2,4) with UV (0.25, 0.75) at its first point — checks
// Z-up → Y-up and the V flip.
inline raw::File axes() {
  raw::File f = baseFile();
  f.materials.push_back(colorMaterial("white", {255, 255, 255}));
  raw::Mesh m;
  m.points = {{1, 2, 3}, {2, 2, 3}, {1, 2, 4}};
  m.uvs = {{0.25f, 0.75f}, {1, 0.75f}, {0.25f, 1}};
  m.faces = {{0, 1, 2, 7}};
  m.groups = {{"white", {0}}};
  m.matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, 10, 20, 30};  // must NOT be applied
  f.objects.push_back(meshObject("tri", m));
  return f;
}

// Four faces; group "A" = {0, 2}, group "B" = {1}, face 3 in no group; material "C" unused; one
// degenerate face (repeated index) and one zero-area face (collinear points) that must be dropped.
inline raw::File groups() {
  raw::File f = baseFile();
  f.materials.push_back(colorMaterial("A", {255, 0, 0}));
  f.materials.push_back(colorMaterial("B", {0, 255, 0}));
  f.materials.push_back(colorMaterial("C", {0, 0, 255}));
  raw::Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}, {3, 0, 0}};
  m.faces = {{0, 1, 2, 0}, {1, 4, 5, 0}, {0, 2, 3, 0}, {1, 5, 2, 0}, {0, 0, 1, 0}, {0, 1, 6, 0}};
  m.groups = {{"A", {0, 2}}, {"B", {1}}};
  f.objects.push_back(meshObject("groups", m));
  return f;
}

// A material exercising the Phong fields, a texture with a UV transform (present, named in upper
// case 8.3), a missing texture, and a refused name.
inline raw::File phong() {
  raw::File f = baseFile();
  raw::Material m = colorMaterial("shiny", {51, 102, 204});
  raw::ColorChunk amb;
  amb.color_24 = raw::Rgb8{10, 20, 30};
  m.ambient = amb;
  m.shininess = raw::Percent{raw::Percent::Kind::Int, 50, 0};
  m.shin2pct = raw::Percent{raw::Percent::Kind::Int, 80, 0};
  m.transparency = raw::Percent{raw::Percent::Kind::Int, 25, 0};
  m.self_ilpct = raw::Percent{raw::Percent::Kind::Int, 0, 0};
  m.two_side = true;
  m.shading = 3;
  raw::MapBlock tex;
  tex.chunk_id = 0xA200;
  tex.amount = raw::Percent{raw::Percent::Kind::Int, 100, 0};
  tex.file = "CHECKERB.PNG";  // on disk: checkerboard.png
  tex.u_scale = 2.0f;
  tex.v_scale = 2.0f;
  tex.u_offset = 0.25f;
  tex.rotation_deg = 30.0f;
  m.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = tex;
  raw::MapBlock spec;
  spec.chunk_id = 0xA204;
  spec.amount = raw::Percent{raw::Percent::Kind::Int, 100, 0};
  spec.file = "MISSING.PNG";
  m.maps[static_cast<size_t>(raw::MapSlot::Specular)] = spec;
  raw::MapBlock self;
  self.chunk_id = 0xA33D;
  self.amount = raw::Percent{raw::Percent::Kind::Int, 100, 0};
  self.file = "../outside.png";  // refused: would leave the model's folder
  m.maps[static_cast<size_t>(raw::MapSlot::SelfIllum)] = self;
  raw::MapBlock bump;
  bump.chunk_id = 0xA230;
  bump.amount = raw::Percent{raw::Percent::Kind::Int, 100, 0};
  bump.file = "BUMP.PNG";
  m.maps[static_cast<size_t>(raw::MapSlot::Bump)] = bump;
  f.materials.push_back(m);
  raw::File q = quad();
  raw::Mesh mesh = *q.objects[0].mesh;
  mesh.groups = {{"shiny", {0, 1}}};
  f.objects.push_back(meshObject("plane", mesh));
  return f;
}

// A faceted strip of 17000 planar quads whose neighbours are not coplanar (z alternates per
// column): 34000 faces on 34002 points become 4 · 17000 = 68000 vertices — more than 16-bit
// indices can address, so the glTF needs UNSIGNED_INT indices.
inline raw::File bigStrip() {
  raw::File f = baseFile();
  f.materials.push_back(colorMaterial("steel", {100, 110, 120}));
  raw::Mesh m;
  const int quads = 17000;
  for (int i = 0; i <= quads; ++i) {
    const float z = static_cast<float>(i % 2);
    m.points.push_back({static_cast<float>(i), 0.0f, z});
    m.points.push_back({static_cast<float>(i), 1.0f, z});
  }
  for (int i = 0; i < quads; ++i) {
    const auto a = static_cast<uint16_t>(2 * i), b = static_cast<uint16_t>(2 * i + 2);
    const auto c = static_cast<uint16_t>(2 * i + 3), d = static_cast<uint16_t>(2 * i + 1);
    m.faces.push_back({a, b, c, 7});
    m.faces.push_back({a, c, d, 7});
  }
  m.smoothing.assign(m.faces.size(), 0);
  std::vector<uint16_t> all(m.faces.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint16_t>(i);
  m.groups = {{"steel", all}};
  f.objects.push_back(meshObject("strip", m));
  return f;
}

// A material library (.mli): two materials, no geometry.
inline raw::File library() {
  raw::File f;
  f.root_id = 0x3DAA;
  f.materials.push_back(colorMaterial("lib_a", {200, 100, 50}));
  raw::Material b = colorMaterial("lib_b", {10, 200, 90});
  b.shin2pct = raw::Percent{raw::Percent::Kind::Float, 0, 0.4f};
  f.materials.push_back(b);
  return f;
}

// A 2×2 RGB PNG (checkerboard), stored uncompressed in zlib — a valid PNG the validator reads.
// A keyframer scene, segment 0..10: the cube mesh "box" drawn three times and a mirrored mesh
// "arm" once.
//  - "rig" (a dummy, node 0): position (0,0,0) at frame 0 → (10,0,0) at frame 10 (two keys, TCB
//    0: a straight line);
//  - "box.a" (node 1, child of rig): pivot (1,0,0), position (0,0,2), no motion of its own;
//  - "box.b" (node 2, child of rig): pivot (1,0,0), position (0,5,0), rotation 90° about Z at
//    frame 0, then 90° more at frame 10 (3DS keys are relative);
//  - "box.c" (node 3, root): pivot 0, position (0,0,−3): a second pivot, so a second glTF mesh;
//  - "arm" (node 4, root): MESH_MATRIX mirrors X (its points are stored mirrored about x = 4),
//    position (4,0,0).
inline raw::KeyframerNode kfNode(uint16_t id, const std::string& name, uint16_t parent,
                                 const std::string& instance, glm::vec3 pivot, glm::vec3 pos) {
  raw::KeyframerNode n;
  n.tag = 0xB002;
  n.node_id = id;
  n.header = raw::NodeHeader{name, 0, 0, parent};
  if (!instance.empty()) n.instance_name = instance;
  n.pivot = pivot;
  raw::Track<glm::vec3> p;
  p.key_count = 1;
  p.keys.push_back({raw::KeyHeader{}, pos});
  n.position = p;
  raw::Track<raw::RotationValue> r;
  r.key_count = 1;
  r.keys.push_back({raw::KeyHeader{}, raw::RotationValue{0.0f, {0, 0, 1}}});
  n.rotation = r;
  raw::Track<glm::vec3> sc;
  sc.key_count = 1;
  sc.keys.push_back({raw::KeyHeader{}, glm::vec3(1.0f)});
  n.scale = sc;
  return n;
}

inline raw::File rig() {
  raw::File f = cube(0);
  f.objects[0].name = "box";
  f.objects[0].mesh->matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  raw::Mesh arm = *f.objects[0].mesh;
  for (glm::vec3& p : arm.points)
    p = {8.0f - (p.x + 2.0f), p.y, p.z};  // object (x+2, y, z), mirrored about x = 4
  arm.matrix = std::array<float, 12>{-1, 0, 0, 0, 1, 0, 0, 0, 1, 8, 0, 0};
  f.objects.push_back(meshObject("arm", arm));
  raw::Keyframer kf;
  kf.segment = std::array<int32_t, 2>{0, 10};
  raw::KeyframerNode dummy = kfNode(0, "$$$DUMMY", 0xFFFF, "rig", {0, 0, 0}, {0, 0, 0});
  raw::KeyHeader at10;
  at10.frame = 10;
  dummy.position->keys.push_back({at10, glm::vec3(10, 0, 0)});
  dummy.position->key_count = 2;
  kf.nodes.push_back(dummy);
  kf.nodes.push_back(kfNode(1, "box", 0, "a", {1, 0, 0}, {0, 0, 2}));
  raw::KeyframerNode b = kfNode(2, "box", 0, "b", {1, 0, 0}, {0, 5, 0});
  const float quarter = 1.5707963267948966f;
  b.rotation->keys[0].value = raw::RotationValue{quarter, {0, 0, 1}};
  b.rotation->keys.push_back({at10, raw::RotationValue{quarter, {0, 0, 1}}});
  b.rotation->key_count = 2;
  kf.nodes.push_back(b);
  kf.nodes.push_back(kfNode(3, "box", 0xFFFF, "c", {0, 0, 0}, {0, 0, -3}));
  kf.nodes.push_back(kfNode(4, "arm", 0xFFFF, "", {0, 0, 0}, {4, 0, 0}));
  f.keyframer = raw::KeyframerHeader{5, "MAXSCENE", 10};
  f.kfdata = kf;
  return f;
}

// "lamps": the cube "cube_flat" (node 0) lit by an omni "bulb" at (0, 0, 5), colour (255, 128, 0),
// multiplier 2, and a spot "beam" at (4, 0, 0) aimed at the origin, hotspot 30°, falloff 60°.
// The keyframer holds the box, the bulb (LIGHT_NODE_TAG, node 1, at (0, 0, 5)), the beam
// (SPOTLIGHT_NODE_TAG, node 2, at (4, 0, 0)) and its target (L_TARGET_NODE_TAG, node 3), which
// moves from the origin at frame 0 to (0, 4, 0) at frame 10.
inline raw::File lamps() {
  raw::File f = cube(0);
  auto lightObject = [](const std::string& name, glm::vec3 at, raw::Rgb8 rgb) {
    raw::Object o;
    o.name = name;
    raw::Light l;
    l.position = at;
    raw::ColorChunk c;
    c.color_24 = rgb;
    l.color = c;
    o.light = l;
    return o;
  };
  raw::Object bulb = lightObject("bulb", {0, 0, 5}, {255, 128, 0});
  bulb.light->multiplier = 2.0f;
  f.objects.push_back(bulb);
  raw::Object beam = lightObject("beam", {4, 0, 0}, {255, 255, 255});
  beam.light->spot = raw::Light::Spot{{0, 0, 0}, 30.0f, 60.0f};
  f.objects.push_back(beam);
  raw::Keyframer kf;
  kf.segment = std::array<int32_t, 2>{0, 10};
  kf.nodes.push_back(kfNode(0, "cube_flat", 0xFFFF, "", {0, 0, 0}, {0, 0, 0}));
  // A light or light-target node: a position track only (3ds keeps no rotation for them).
  auto lightNode = [](uint16_t id, const std::string& name, uint16_t tag, glm::vec3 pos) {
    raw::KeyframerNode n = kfNode(id, name, 0xFFFF, "", {0, 0, 0}, pos);
    n.tag = tag;
    n.rotation.reset();
    n.scale.reset();
    return n;
  };
  kf.nodes.push_back(lightNode(1, "bulb", 0xB005, {0, 0, 5}));
  kf.nodes.push_back(lightNode(2, "beam", 0xB007, {4, 0, 0}));
  raw::KeyframerNode t = lightNode(3, "beam", 0xB006, {0, 0, 0});
  raw::KeyHeader at10;
  at10.frame = 10;
  t.position->keys.push_back({at10, glm::vec3(0, 4, 0)});
  t.position->key_count = 2;
  kf.nodes.push_back(t);
  f.keyframer = raw::KeyframerHeader{5, "MAXSCENE", 10};
  f.kfdata = kf;
  return f;
}

inline std::vector<uint8_t> checkerPng();

inline std::vector<std::pair<std::string, raw::File>> all() {
  return {{"quad.3ds", quad()},       {"cube_flat.3ds", cube(0)}, {"cube_smooth.3ds", cube(1)},
          {"axes.3ds", axes()},       {"groups.3ds", groups()},   {"phong.3ds", phong()},
          {"library.mli", library()}, {"big.3ds", bigStrip()},    {"rig.3ds", rig()},
          {"lamps.3ds", lamps()}};
}

namespace detail {
inline uint32_t crc32(const uint8_t* p, size_t n, uint32_t c = 0xFFFFFFFFu) {
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c;
}
inline uint32_t adler32(const std::vector<uint8_t>& d) {
  uint32_t a = 1, b = 0;
  for (uint8_t x : d) {
    a = (a + x) % 65521;
    b = (b + a) % 65521;
  }
  return (b << 16) | a;
}
inline void be32(std::vector<uint8_t>& o, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) o.push_back(static_cast<uint8_t>(v >> s));
}
inline void pngChunk(std::vector<uint8_t>& o, const char* type, const std::vector<uint8_t>& data) {
  be32(o, static_cast<uint32_t>(data.size()));
  std::vector<uint8_t> td(type, type + 4);
  td.insert(td.end(), data.begin(), data.end());
  o.insert(o.end(), td.begin(), td.end());
  be32(o, crc32(td.data(), td.size()) ^ 0xFFFFFFFFu);
}
}  // namespace detail

inline std::vector<uint8_t> checkerPng() {
  using namespace detail;
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  std::vector<uint8_t> ihdr;
  be32(ihdr, 2);
  be32(ihdr, 2);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8-bit RGB
  pngChunk(png, "IHDR", ihdr);
  std::vector<uint8_t> raw_rows = {0, 255, 255, 255, 0, 0, 0, 0, 0, 0, 0, 255, 255, 255};
  std::vector<uint8_t> z = {0x78, 0x01, 0x01};  // zlib header, one stored block (final)
  uint16_t len = static_cast<uint16_t>(raw_rows.size());
  z.push_back(static_cast<uint8_t>(len & 0xFF));
  z.push_back(static_cast<uint8_t>(len >> 8));
  z.push_back(static_cast<uint8_t>(~len & 0xFF));
  z.push_back(static_cast<uint8_t>((~len >> 8) & 0xFF));
  z.insert(z.end(), raw_rows.begin(), raw_rows.end());
  be32(z, adler32(raw_rows));
  pngChunk(png, "IDAT", z);
  pngChunk(png, "IEND", {});
  return png;
}

inline void writeBytes(const std::filesystem::path& p, const std::vector<uint8_t>& b) {
  std::ofstream o(p, std::ios::binary);
  o.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

// Writes every fixture and checkerboard.png into dir (created).
inline void writeFixtures(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  for (const auto& [name, file] : all()) writeBytes(dir / name, w3ds::write3ds(file));
  writeBytes(dir / "checkerboard.png", checkerPng());
}

}  // namespace p3ds::fixtures
