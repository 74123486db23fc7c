// Scene-level chunks, meshes, lights, cameras, the keyframer header, chunk order, ReadOptions.
#include "fixtures.h"

namespace p3ds::test {
namespace {

using w3ds::ChunkWriter;

// A mesh "box" with 4 points, 3 faces, groups "B" = {2, 0} and "A" = {1} (not contiguous, not
// sorted), smoothing, UVs, flags, matrix, colour and a box map; FACE_ARRAY before POINT_ARRAY.
void writeTestMesh(ChunkWriter& w) {
  w.open(chunk::N_TRI_OBJECT);
  w.open(chunk::FACE_ARRAY);
  w.u16(3);
  w.u16(0), w.u16(1), w.u16(2), w.u16(0x7);
  w.u16(0), w.u16(2), w.u16(3), w.u16(0x3);
  w.u16(1), w.u16(2), w.u16(3), w.u16(0x18);
  w.open(chunk::MSH_MAT_GROUP);
  w.str("B");
  w.u16(2);
  w.u16(2), w.u16(0);
  w.close();
  w.open(chunk::MSH_MAT_GROUP);
  w.str("A");
  w.u16(1);
  w.u16(1);
  w.close();
  w.open(chunk::SMOOTH_GROUP);
  w.u32(1), w.u32(0), w.u32(0x80000003u);
  w.close();
  w.open(chunk::MSH_BOXMAP);
  for (const char* s : {"F", "BK", "L", "R", "T", "BT"}) w.str(s);
  w.close();
  w.close();
  w.open(chunk::POINT_ARRAY);
  w.u16(4);
  const float p[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 2.5f};
  for (float x : p) w.f32(x);
  w.close();
  w.open(chunk::POINT_FLAG_ARRAY);
  w.u16(4);
  w.u16(1), w.u16(2), w.u16(3), w.u16(4);
  w.close();
  w.open(chunk::TEX_VERTS);
  w.u16(4);
  const float uv[8] = {0, 0, 1, 0, 1, 1, 0, 0.5f};
  for (float x : uv) w.f32(x);
  w.close();
  w.open(chunk::MESH_MATRIX);
  for (int i = 0; i < 12; ++i) w.f32(static_cast<float>(i) * 0.5f);
  w.close();
  w.open(chunk::MESH_COLOR);
  w.u8(7);
  w.close();
  w.close();
}

std::vector<uint8_t> sceneFile() {
  ChunkWriter w;
  w.open(chunk::M3DMAGIC);
  w.u32Chunk(chunk::M3D_VERSION, 3);
  w.open(chunk::KFDATA);  // keyframer before MDATA: any order
  w.open(chunk::KFSEG);   // first and last frame
  w.i32(0), w.i32(100);
  w.close();
  w.open(chunk::KFHDR);
  w.i16(5);
  w.str("MAXSCENE");
  w.i32(100);
  w.close();
  w.open(chunk::OBJECT_NODE_TAG);  // a node with only its id (tests/reader/keyframer_test.cpp reads the rest)
  w.i16Chunk(chunk::NODE_ID, 0);
  w.close();
  w.close();
  w.open(chunk::MDATA);
  w.u32Chunk(chunk::MESH_VERSION, 3);
  w.open(chunk::AMBIENT_LIGHT);
  w.colorF({0.15f, 0.15f, 0.15f});
  w.close();
  w.floatChunk(chunk::MASTER_SCALE, 2.54f);
  w.open(chunk::VIEWPORT_LAYOUT);  // viewport layout: skipped
  w.u16(5);
  w.close();
  w.open(chunk::MAT_ENTRY);
  w.stringChunk(chunk::MAT_NAME, "A");
  w.close();
  w.open(chunk::NAMED_OBJECT);
  w.str("Box01");
  w.flag(chunk::OBJ_HIDDEN);       // hidden
  w.flag(chunk::OBJ_DOESNT_CAST);  // doesn't cast
  writeTestMesh(w);
  w.close();
  w.open(chunk::NAMED_OBJECT);
  w.str("Light01");
  w.open(chunk::N_DIRECT_LIGHT);
  w.f32(-3), w.f32(3), w.f32(3);
  w.colorF({1.0f, 0.9f, 0.8f});
  w.flag(chunk::DL_OFF);
  w.flag(chunk::DL_ATTENUATE);
  w.floatChunk(chunk::DL_INNER_RANGE, 10.0f);
  w.floatChunk(chunk::DL_OUTER_RANGE, 100.0f);
  w.floatChunk(chunk::DL_MULTIPLIER, 1.5f);
  w.open(chunk::DL_SPOTLIGHT);
  w.f32(0), w.f32(0), w.f32(0), w.f32(30), w.f32(45);
  w.flag(chunk::DL_SHADOWED);  // shadowed: inside the spot, ignored
  w.close();
  w.close();
  w.close();
  w.open(chunk::NAMED_OBJECT);
  w.str("Camera01");
  w.open(chunk::N_CAMERA);
  w.f32(0), w.f32(-10), w.f32(2), w.f32(0), w.f32(0), w.f32(0), w.f32(5), w.f32(43.456f);
  w.flag(chunk::CAM_SEE_CONE);
  w.open(chunk::CAM_RANGES);
  w.f32(1), w.f32(1000);
  w.close();
  w.close();
  w.close();
  w.close();
  w.close();
  return w.take();
}

TEST(ReaderScene, VersionsScaleAmbientKeyframer) {
  ReadResult r = readBytes(sceneFile());
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.items().empty()) << allDiagnostics(r.diagnostics);
  EXPECT_EQ(r.file.root_id, chunk::M3DMAGIC);
  EXPECT_EQ(r.file.m3d_version, 3u);
  EXPECT_EQ(r.file.mesh_version, 3u);
  EXPECT_EQ(r.file.master_scale, 2.54f);
  EXPECT_EQ(r.file.ambient_light->color_f, (raw::RgbF{0.15f, 0.15f, 0.15f}));
  ASSERT_TRUE(r.file.keyframer);
  EXPECT_EQ(r.file.keyframer->revision, 5);
  EXPECT_EQ(r.file.keyframer->name, "MAXSCENE");
  EXPECT_EQ(r.file.keyframer->animation_length, 100);
  ASSERT_TRUE(r.file.kfdata);
  EXPECT_EQ(r.file.kfdata->segment, (std::array<int32_t, 2>{0, 100}));
  ASSERT_EQ(r.file.kfdata->nodes.size(), 1u);
  EXPECT_EQ(r.file.kfdata->nodes[0].node_id, 0);
  EXPECT_EQ(r.file.size, sceneFile().size());
}

TEST(ReaderScene, MeshWithNonContiguousGroups) {
  ReadResult r = readBytes(sceneFile());
  ASSERT_EQ(r.file.objects.size(), 3u);
  const raw::Object& o = r.file.objects[0];
  EXPECT_EQ(o.name, "Box01");
  EXPECT_EQ(o.flags, (1u << 0) | (1u << 2));
  ASSERT_TRUE(o.mesh);
  EXPECT_FALSE(o.light || o.camera);
  const raw::Mesh& m = *o.mesh;
  ASSERT_EQ(m.points.size(), 4u);
  EXPECT_EQ(m.points[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(m.points[3], glm::vec3(0, 1, 2.5f));
  EXPECT_EQ(m.point_flags, (std::vector<uint16_t>{1, 2, 3, 4}));
  ASSERT_EQ(m.uvs.size(), 4u);
  EXPECT_EQ(m.uvs[3], glm::vec2(0, 0.5f));
  ASSERT_EQ(m.faces.size(), 3u);
  EXPECT_EQ(m.faces[1].a, 0);
  EXPECT_EQ(m.faces[1].b, 2);
  EXPECT_EQ(m.faces[1].c, 3);
  EXPECT_EQ(m.faces[1].flags, 3);
  EXPECT_EQ(m.faces[2].flags, 0x18);
  ASSERT_EQ(m.groups.size(), 2u);
  EXPECT_EQ(m.groups[0].material, "B");
  EXPECT_EQ(m.groups[0].faces, (std::vector<uint16_t>{2, 0}));
  EXPECT_EQ(m.groups[1].material, "A");
  EXPECT_EQ(m.groups[1].faces, (std::vector<uint16_t>{1}));
  EXPECT_EQ(m.smoothing, (std::vector<uint32_t>{1, 0, 0x80000003u}));
  ASSERT_TRUE(m.matrix);
  EXPECT_EQ((*m.matrix)[0], 0.0f);
  EXPECT_EQ((*m.matrix)[11], 5.5f);
  EXPECT_EQ(m.color, 7);
  EXPECT_EQ(m.boxmap, (std::vector<std::string>{"F", "BK", "L", "R", "T", "BT"}));
}

TEST(ReaderScene, Light) {
  ReadResult r = readBytes(sceneFile());
  const raw::Object& o = r.file.objects.at(1);
  EXPECT_EQ(o.name, "Light01");
  ASSERT_TRUE(o.light);
  const raw::Light& l = *o.light;
  EXPECT_EQ(l.position, glm::vec3(-3, 3, 3));
  EXPECT_EQ(l.color->color_f, (raw::RgbF{1.0f, 0.9f, 0.8f}));
  EXPECT_TRUE(l.off);
  EXPECT_TRUE(l.attenuate);
  EXPECT_EQ(l.attenuation_inner, 10.0f);
  EXPECT_EQ(l.attenuation_outer, 100.0f);
  EXPECT_EQ(l.multiplier, 1.5f);
  ASSERT_TRUE(l.spot);
  EXPECT_EQ(l.spot->target, glm::vec3(0));
  EXPECT_EQ(l.spot->hotspot_deg, 30.0f);
  EXPECT_EQ(l.spot->falloff_deg, 45.0f);
}

TEST(ReaderScene, Camera) {
  ReadResult r = readBytes(sceneFile());
  const raw::Object& o = r.file.objects.at(2);
  EXPECT_EQ(o.name, "Camera01");
  ASSERT_TRUE(o.camera);
  EXPECT_EQ(o.camera->position, glm::vec3(0, -10, 2));
  EXPECT_EQ(o.camera->target, glm::vec3(0));
  EXPECT_EQ(o.camera->roll_deg, 5.0f);
  EXPECT_EQ(o.camera->lens_mm, 43.456f);
  EXPECT_EQ(o.camera->near_range, 1.0f);
  EXPECT_EQ(o.camera->far_range, 1000.0f);
}

TEST(ReaderOptions, MaterialsOnlySkipsObjectsAndKeyframer) {
  ReadResult r = readBytes(sceneFile(), ReadOptions::materialsOnly());
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.file.materials.size(), 1u);
  EXPECT_TRUE(r.file.objects.empty());
  EXPECT_FALSE(r.file.keyframer);
  EXPECT_EQ(r.file.mesh_version, 3u);  // cheap scene fields are still read
}

// A garbage mesh: with materialsOnly it is skipped by length, not decoded (no diagnostics).
TEST(ReaderOptions, MaterialsOnlyDoesNotDecodeGarbageMesh) {
  auto bytes = inMdata([](ChunkWriter& w) {
    w.open(chunk::NAMED_OBJECT);
    w.str("junk");
    w.open(chunk::N_TRI_OBJECT);
    w.open(chunk::POINT_ARRAY);
    w.u16(65535);  // far more points than bytes
    w.u32(1), w.u32(2);
    w.close();
    w.rawChunk(chunk::FACE_ARRAY, 0);  // zero length
    w.close();
    w.close();
    w.open(chunk::MAT_ENTRY);
    w.stringChunk(chunk::MAT_NAME, "after");
    w.close();
  });
  ReadResult full = readBytes(bytes);
  EXPECT_TRUE(full.diagnostics.hasErrors());
  ReadResult mo = readBytes(bytes, ReadOptions::materialsOnly());
  EXPECT_TRUE(mo.diagnostics.items().empty()) << allDiagnostics(mo.diagnostics);
  EXPECT_TRUE(mo.file.objects.empty());
  ASSERT_EQ(mo.file.materials.size(), 1u);
  EXPECT_EQ(mo.file.materials[0].name, "after");
  // Meshes off but lights on: the object is listed, its mesh is not decoded.
  ReadOptions o;
  o.meshes = false;
  ReadResult nm = readBytes(bytes, o);
  EXPECT_TRUE(nm.diagnostics.items().empty()) << allDiagnostics(nm.diagnostics);
  ASSERT_EQ(nm.file.objects.size(), 1u);
  EXPECT_FALSE(nm.file.objects[0].mesh);
}

TEST(ReaderOptions, MaterialsOffSkipsMaterials) {
  ReadOptions o;
  o.materials = false;
  ReadResult r = readBytes(sceneFile(), o);
  EXPECT_TRUE(r.file.materials.empty());
  EXPECT_EQ(r.file.objects.size(), 3u);
}

TEST(ReaderOptions, DepthBound) {
  ReadOptions o;
  o.max_depth = 2;  // M3DMAGIC/MDATA allowed, MAT_ENTRY (depth 3) not
  ReadResult r = readBytes(sceneFile(), o);
  EXPECT_TRUE(r.file.materials.empty());
  EXPECT_TRUE(
      hasDiagnostic(r.diagnostics, Severity::Error, "M3DMAGIC/MDATA/MAT_ENTRY", "nesting deeper than 2"));
}

// writer3ds writes every raw field; reading it back gives the same values.
TEST(Writer3ds, RoundTripThroughTheReader) {
  ReadResult a = readBytes(sceneFile());
  // Add a material with one of everything, through raw structures this time.
  raw::Material m;
  m.name = "RT";
  m.ambient = raw::ColorChunk{};
  m.ambient->color_24 = raw::Rgb8{1, 2, 3};
  m.ambient->lin_color_f = raw::RgbF{0.1f, 0.2f, 0.3f};
  m.shin3pct = raw::Percent{raw::Percent::Kind::Float, 0, 0.33f};
  m.wire_size = 1.0f;
  m.two_side = m.phongsoft = m.use_refblur = true;
  raw::MapBlock b;
  b.file = "X.TGA";
  b.bump_percent = 77;
  b.tiling_old = 3;
  m.maps[static_cast<size_t>(raw::MapSlot::Bump)] = b;
  m.masks[static_cast<size_t>(raw::MapSlot::Reflection)] = b;
  m.acubic = raw::Acubic{1, 2, 3, 4, 5};
  a.file.materials.push_back(m);
  const auto bytes = w3ds::write3ds(a.file);
  ReadResult b2 = readBytes(bytes);
  ASSERT_TRUE(b2.ok);
  EXPECT_TRUE(b2.diagnostics.items().empty()) << allDiagnostics(b2.diagnostics);
  const raw::File& f = b2.file;
  EXPECT_EQ(f.m3d_version, 3u);
  EXPECT_EQ(f.master_scale, 2.54f);
  EXPECT_EQ(f.keyframer->name, "MAXSCENE");
  ASSERT_EQ(f.materials.size(), 2u);
  const raw::Material& r = f.materials[1];
  EXPECT_EQ(r.name, "RT");
  EXPECT_EQ(r.ambient->color_24, (raw::Rgb8{1, 2, 3}));
  EXPECT_EQ(r.ambient->lin_color_f, (raw::RgbF{0.1f, 0.2f, 0.3f}));
  EXPECT_FLOAT_EQ(r.shin3pct->float_value, 0.33f);
  EXPECT_TRUE(r.two_side && r.phongsoft && r.use_refblur && !r.wire);
  EXPECT_EQ(r.map(raw::MapSlot::Bump)->bump_percent, 77);
  EXPECT_EQ(r.map(raw::MapSlot::Bump)->chunk_id, chunk::MAT_BUMPMAP);
  EXPECT_EQ(r.mask(raw::MapSlot::Reflection)->chunk_id, chunk::MAT_REFLMASK);
  EXPECT_EQ(r.mask(raw::MapSlot::Reflection)->tiling_old, 3);
  EXPECT_EQ(r.acubic->nth_frame, 5);
  ASSERT_EQ(f.objects.size(), 3u);
  const raw::Mesh& me = *f.objects[0].mesh;
  const raw::Mesh& ma = *a.file.objects[0].mesh;
  EXPECT_EQ(me.points, ma.points);
  EXPECT_EQ(me.uvs, ma.uvs);
  EXPECT_EQ(me.smoothing, ma.smoothing);
  EXPECT_EQ(me.groups.at(0).faces, ma.groups.at(0).faces);
  EXPECT_EQ(me.boxmap, ma.boxmap);
  EXPECT_EQ(f.objects[0].flags, a.file.objects[0].flags);
  EXPECT_EQ(f.objects[1].light->multiplier, 1.5f);
  EXPECT_EQ(f.objects[1].light->spot->falloff_deg, 45.0f);
  EXPECT_EQ(f.objects[2].camera->lens_mm, 43.456f);
}

TEST(Writer3ds, LengthsAreBackPatched) {
  ChunkWriter w;
  w.open(chunk::M3DMAGIC);
  w.open(chunk::M3D_VERSION);
  w.u32(3);
  w.close();
  w.flag(chunk::MAT_TWO_SIDE);
  w.rawChunk(0x1234, 0, {});
  w.close();
  const auto b = w.take();
  ASSERT_EQ(b.size(), 6u + 10u + 6u + 6u);
  const std::vector<uint8_t> expect = {0x4D, 0x4D, 28,   0,    0, 0, 0x02, 0x00, 10,   0,    0, 0, 3, 0,
                                       0,    0,    0x81, 0xA0, 6, 0, 0,    0,    0x34, 0x12, 0, 0, 0, 0};
  EXPECT_EQ(b, expect);
}

}  // namespace
}  // namespace p3ds::test
