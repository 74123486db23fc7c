// Fixtures for the mutation test and the fuzz seed corpus (see seeds.h). Values are arbitrary
// but cover every decoded field, so mutations reach every sub-decoder of the reader.
#include "seeds.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "reader/raw3ds.h"
#include "writer3ds/writer3ds.h"

namespace p3ds::fuzz {
namespace {

raw::MapBlock mapBlock(uint16_t id, const std::string& file) {
  raw::MapBlock m;
  m.chunk_id = id;
  m.amount = raw::Percent{raw::Percent::Kind::Int, 75, 0.0f};
  m.file = file;
  m.tiling = 0x0002;
  m.blur = 0.1f;
  m.u_scale = 2.0f;
  m.v_scale = 0.5f;
  m.u_offset = 0.25f;
  m.v_offset = -0.5f;
  m.rotation_deg = 45.0f;
  m.col1 = raw::Rgb8{0, 0, 0};
  m.col2 = raw::Rgb8{255, 255, 255};
  return m;
}

raw::Material fullMaterial(const std::string& name) {
  raw::Material m;
  m.name = name;
  m.ambient = raw::ColorChunk{};
  m.ambient->color_24 = raw::Rgb8{25, 140, 25};
  m.diffuse = raw::ColorChunk{};
  m.diffuse->color_24 = raw::Rgb8{25, 140, 25};
  m.diffuse->lin_color_24 = raw::Rgb8{5, 60, 5};
  m.specular = raw::ColorChunk{};
  m.specular->color_f = raw::RgbF{0.9f, 0.9f, 0.9f};
  m.specular->lin_color_f = raw::RgbF{0.8f, 0.8f, 0.8f};
  m.shininess = raw::Percent{raw::Percent::Kind::Int, 30, 0.0f};
  m.shin2pct = raw::Percent{raw::Percent::Kind::Float, 0, 1.0f};
  m.shin3pct = raw::Percent{raw::Percent::Kind::Int, 5, 0.0f};
  m.transparency = raw::Percent{raw::Percent::Kind::Int, 20, 0.0f};
  m.xpfall = raw::Percent{raw::Percent::Kind::Int, -10, 0.0f};
  m.refblur = raw::Percent{raw::Percent::Kind::Float, 0, 0.3f};
  m.self_ilpct = raw::Percent{raw::Percent::Kind::Int, 10, 0.0f};
  m.wire_size = 1.0f;
  m.shading = 3;
  m.acubic = raw::Acubic{0, 2, 0x09, 256, 1};
  m.two_side = m.phongsoft = m.xpfallin = m.use_xpfall = m.decal = m.additive = true;
  const char* files[raw::kMapSlotCount] = {"DIFFUSE.PNG", "TEX2.PNG", "OPAC.PNG", "BUMP.PNG",
                                           "SPEC.PNG",    "SHIN.PNG", "SELF.PNG", "REFL.PNG"};
  for (size_t s = 0; s < raw::kMapSlotCount; ++s) {
    auto slot = static_cast<raw::MapSlot>(s);
    m.maps[s] = mapBlock(w3ds::mapChunkId(slot), files[s]);
    if (s % 2 == 0) m.masks[s] = mapBlock(w3ds::maskChunkId(slot), "MASK.PNG");
  }
  m.maps[static_cast<size_t>(raw::MapSlot::Bump)]->bump_percent = 25;
  m.maps[static_cast<size_t>(raw::MapSlot::Texture1)]->tiling_old = 0x0001;
  m.maps[static_cast<size_t>(raw::MapSlot::Texture1)]->blur_old = 3.0f;
  m.maps[static_cast<size_t>(raw::MapSlot::Texture1)]->rcol = raw::Rgb8{255, 0, 0};
  return m;
}

raw::Mesh cubeMesh(const std::string& mat_a, const std::string& mat_b) {
  raw::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.points.push_back(
        {static_cast<float>(i & 1), static_cast<float>((i >> 1) & 1), static_cast<float>((i >> 2) & 1)});
  for (int i = 0; i < 8; ++i) m.uvs.push_back({static_cast<float>(i & 1), static_cast<float>((i >> 1) & 1)});
  m.point_flags.assign(8, 0);
  const uint16_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (auto& t : f) m.faces.push_back({t[0], t[1], t[2], 7});
  raw::MaterialGroup a{mat_a, {0, 1, 2, 3, 4, 5}};
  raw::MaterialGroup b{mat_b, {6, 8, 7, 9, 10, 11}};
  m.groups = {a, b};
  for (size_t i = 0; i < 12; ++i) m.smoothing.push_back(i < 6 ? 1u : (1u << (i % 5)));
  m.matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  m.color = 3;
  return m;
}

raw::File fullScene() {
  raw::File f;
  f.root_id = 0x4D4D;
  f.m3d_version = 3;
  f.mesh_version = 3;
  f.master_scale = 1.0f;
  f.ambient_light = raw::ColorChunk{};
  f.ambient_light->color_f = raw::RgbF{0.15f, 0.15f, 0.15f};
  f.materials.push_back(fullMaterial("green"));
  raw::Material plain;
  plain.name = "01 - Default";
  plain.diffuse = raw::ColorChunk{};
  plain.diffuse->color_24 = raw::Rgb8{150, 150, 150};
  plain.shading = 1;
  f.materials.push_back(plain);
  raw::Object cube;
  cube.name = "Box01";
  cube.mesh = cubeMesh("green", "01 - Default");
  f.objects.push_back(cube);
  raw::Object lamp;
  lamp.name = "Omni01";
  lamp.light = raw::Light{};
  lamp.light->position = {-3, 3, 3};
  lamp.light->color = raw::ColorChunk{};
  lamp.light->color->color_f = raw::RgbF{1, 1, 1};
  lamp.light->multiplier = 1.5f;
  lamp.light->spot = raw::Light::Spot{{0, 0, 0}, 30.0f, 45.0f};
  lamp.light->attenuation_inner = 1.0f;
  lamp.light->attenuation_outer = 10.0f;
  lamp.light->attenuate = true;
  f.objects.push_back(lamp);
  raw::Object cam;
  cam.name = "Camera01";
  cam.camera = raw::Camera{};
  cam.camera->position = {0, -5, 2};
  cam.camera->target = {0, 0, 0};
  cam.camera->roll_deg = 5;
  cam.camera->lens_mm = 43.456f;
  cam.camera->near_range = 0.1f;
  cam.camera->far_range = 100.0f;
  f.objects.push_back(cam);
  f.keyframer = raw::KeyframerHeader{5, "MAXSCENE", 100};
  return f;
}

// A keyframer over fullScene(): a dummy holding two instances of Box01 (one with a pivot and
// TCB keys, rotating), the camera with its target, and the light.
raw::KeyframerNode kfNode(uint16_t tag, uint16_t id, const std::string& name, uint16_t parent) {
  raw::KeyframerNode n;
  n.tag = tag;
  n.node_id = id;
  n.header = raw::NodeHeader{name, 0, 0, parent};
  return n;
}
raw::Track<glm::vec3> vecTrack(std::vector<std::pair<int32_t, glm::vec3>> keys) {
  raw::Track<glm::vec3> t;
  t.key_count = static_cast<uint32_t>(keys.size());
  for (const auto& [f, v] : keys) {
    raw::TrackKey<glm::vec3> k;
    k.header.frame = f;
    k.value = v;
    t.keys.push_back(k);
  }
  return t;
}
raw::Track<raw::RotationValue> rotTrack(std::vector<std::pair<int32_t, raw::RotationValue>> keys) {
  raw::Track<raw::RotationValue> t;
  t.key_count = static_cast<uint32_t>(keys.size());
  for (const auto& [f, v] : keys) {
    raw::TrackKey<raw::RotationValue> k;
    k.header.frame = f;
    k.value = v;
    t.keys.push_back(k);
  }
  return t;
}

raw::File keyframerScene() {
  raw::File f = fullScene();
  raw::Keyframer k;
  k.segment = std::array<int32_t, 2>{0, 30};
  k.current_frame = 0;
  raw::KeyframerNode group = kfNode(0xB002, 0, "$$$DUMMY", 0xFFFF);
  group.instance_name = "Group01";
  group.position = vecTrack({{0, {0, 0, 1}}});
  group.rotation = rotTrack({{0, {0.0f, {0, 0, 1}}}});
  group.scale = vecTrack({{0, {1, 1, 1}}});
  raw::KeyframerNode a = kfNode(0xB002, 1, "Box01", 0);
  a.instance_name = "a";
  a.pivot = glm::vec3(0.5f, 0, 0);
  a.position = vecTrack({{0, {0, 0, 0}}, {15, {2, 0, 0}}, {30, {2, 2, 0}}});
  a.position->keys[1].header.flags = 0x1F;
  a.position->keys[1].header.tension = 0.5f;
  a.position->keys[1].header.continuity = -0.25f;
  a.position->keys[1].header.bias = 0.25f;
  a.position->keys[1].header.ease_to = 0.3f;
  a.position->keys[1].header.ease_from = 0.2f;
  a.rotation = rotTrack({{0, {0.0f, {0, 0, 1}}}, {30, {1.5707964f, {0, 0, 1}}}});
  a.scale = vecTrack({{0, {1, 1, 1}}, {30, {2, 1, 1}}});
  raw::KeyframerNode b = kfNode(0xB002, 2, "Box01", 0);
  b.instance_name = "b";
  b.position = vecTrack({{0, {-3, 0, 0}}});
  b.rotation = rotTrack({{0, {0.0f, {0, 0, 1}}}});
  b.scale = vecTrack({{0, {1, 1, 1}}});
  raw::KeyframerNode cam = kfNode(0xB003, 3, "Camera01", 0xFFFF);
  cam.position = vecTrack({{0, {0, -5, 2}}, {30, {1, -5, 2}}});
  raw::Track<float> fov;
  fov.key_count = 1;
  fov.keys = {{raw::KeyHeader{}, 45.0f}};
  cam.fov = fov;
  cam.roll = fov;
  raw::KeyframerNode target = kfNode(0xB004, 4, "Camera01", 0xFFFF);
  target.position = vecTrack({{0, {0, 0, 0}}});
  raw::KeyframerNode light = kfNode(0xB007, 5, "Omni01", 0xFFFF);
  light.position = vecTrack({{0, {-3, 3, 3}}});
  k.nodes = {group, a, b, cam, target, light};
  f.kfdata = k;
  return f;
}

}  // namespace

std::vector<Seed> writerFixtures() {
  std::vector<Seed> out;
  const raw::File scene = fullScene();
  out.push_back({"fixture:full_scene", w3ds::write3ds(scene)});
  const raw::File animated = keyframerScene();
  out.push_back({"fixture:keyframer", w3ds::write3ds(animated)});
  {  // hostile keyframer: parent loops, a node its own parent, a parent past the end, NaN keys,
     // a zero-length rotation axis, a track claiming 2^31 keys
    raw::File h = animated;
    auto& n = h.kfdata->nodes;
    n[0].header->parent = 2;  // 0 → 2 → 0: a loop
    n[2].header->parent = 0;
    n[1].header->parent = 1;    // itself
    n[3].header->parent = 999;  // no such node
    n[1].position->keys[0].value = glm::vec3(std::nanf(""), 0, 0);
    n[1].rotation->keys[1].value.axis = glm::vec3(0);
    n[1].scale->key_count = 0x80000000u;
    out.push_back({"fixture:keyframer_hostile", w3ds::write3ds(h)});
  }

  raw::File lib;
  lib.root_id = 0x3DAA;
  lib.materials = {fullMaterial("libmat"), fullMaterial("libmat2")};
  out.push_back({"fixture:material_library", w3ds::write3ds(lib)});

  raw::File longnames = scene;  // lib3ds overflows on names of 64+ characters (§4.3)
  const std::string long_name(100, 'N');
  longnames.materials[0].name = long_name;
  longnames.objects[0].name = std::string(300, 'O');
  longnames.objects[0].mesh->groups[0].material = long_name;
  out.push_back({"fixture:long_names", w3ds::write3ds(longnames)});

  {  // a zero-length chunk inside a material (hangs lib3ds and three.js, §4.3)
    w3ds::ChunkWriter w;
    w.open(0x4D4D);
    w.open(0x3D3D);
    w.open(0xAFFF);
    w.stringChunk(0xA000, "zero");
    w.rawChunk(0xA020, 0);
    w.intPercent(0xA040, 40);
    w.close();
    w.close();
    w.close();
    out.push_back({"fixture:zero_length_child", w.take()});
  }
  {  // a child overrunning its parent, then a second material that must survive
    w3ds::ChunkWriter w;
    w.open(0x4D4D);
    w.open(0x3D3D);
    w.open(0xAFFF);
    w.stringChunk(0xA000, "over");
    w.rawChunk(0xA040, 500, std::vector<uint8_t>{0x30, 0x00, 0x08, 0x00, 0x00, 0x00, 0x28, 0x00});
    w.close();
    w3ds::writeMaterial(w, fullMaterial("after"));
    w.close();
    w.close();
    out.push_back({"fixture:overrunning_child", w.take()});
  }
  {  // 100 bytes of garbage after the root
    auto b = w3ds::write3ds(scene);
    for (int i = 0; i < 100; ++i) b.push_back(static_cast<uint8_t>(i * 37));
    out.push_back({"fixture:trailing_garbage", b});
  }
  {  // truncated by 40 bytes
    auto b = w3ds::write3ds(scene);
    b.resize(b.size() - 40);
    out.push_back({"fixture:truncated", b});
  }
  return out;
}

std::vector<Seed> corpusFiles(const std::filesystem::path& dir, size_t max_bytes) {
  namespace fs = std::filesystem;
  std::vector<Seed> out;
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) return out;
  std::vector<fs::path> paths;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const std::string rel = fs::relative(it->path(), dir, ec).generic_string();
    if (rel.rfind("peers/", 0) == 0) continue;
    // testFormatDetection is a .3ds without an extension.
    if (ext == ".3ds" || ext == ".mli" || it->path().filename() == "testFormatDetection")
      paths.push_back(it->path());
  }
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    if (fs::file_size(p, ec) > max_bytes) continue;
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    std::vector<uint8_t> b(text.begin(), text.end());
    out.push_back({fs::relative(p, dir, ec).generic_string(), std::move(b)});
  }
  return out;
}

}  // namespace p3ds::fuzz
