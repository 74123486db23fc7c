// Malformed input, one case per test (docs/FORMAT_3DS.md §2), and a truncation sweep
// over every prefix of several valid files. Each must end cleanly: no crash, no hang, no
// out-of-bounds read (run under ASan/UBSan too), and a diagnostic naming offset and chunk path.
#include <cstring>

#include "fixtures.h"

namespace p3ds::test {
namespace {

using w3ds::ChunkWriter;

void twoMaterials(ChunkWriter& w, const std::function<void(ChunkWriter&)>& inFirst) {
  w.open(chunk::MAT_ENTRY);
  w.stringChunk(chunk::MAT_NAME, "first");
  inFirst(w);
  w.close();
  w.open(chunk::MAT_ENTRY);
  w.stringChunk(chunk::MAT_NAME, "second");
  w.intPercent(chunk::MAT_SHININESS, 42);
  w.close();
}

// lib3ds and three.js loop forever on a zero length (§4.3).
TEST(ReaderMalformed, LengthZeroEndsTheParent) {
  std::vector<uint8_t> bytes;
  size_t bad_at = 0;
  bytes = inMdata([&](ChunkWriter& w) {
    twoMaterials(w, [&](ChunkWriter& x) {
      bad_at = x.size();
      x.rawChunk(chunk::MAT_DIFFUSE, 0);
      x.intPercent(chunk::MAT_SHIN2PCT, 10);  // after the bad chunk: not reached
    });
  });
  ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.file.materials.size(), 2u);
  EXPECT_EQ(r.file.materials[0].name, "first");
  EXPECT_FALSE(r.file.materials[0].diffuse);
  EXPECT_FALSE(r.file.materials[0].shin2pct);
  EXPECT_EQ(r.file.materials[1].shininess->int_value, 42);  // later materials are fine
  ASSERT_EQ(r.diagnostics.items().size(), 1u) << allDiagnostics(r.diagnostics);
  const Diagnostic& d = r.diagnostics.items()[0];
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.file, "test.3ds");
  EXPECT_EQ(d.offset, bad_at);
  EXPECT_EQ(d.where, "M3DMAGIC/MDATA/MAT_ENTRY/MAT_DIFFUSE");
  EXPECT_NE(d.message.find("length 0"), std::string::npos);
  EXPECT_NE(d.str().find("test.3ds @0x"), std::string::npos);
}

TEST(ReaderMalformed, LengthFiveEndsTheParent) {
  auto bytes = inMdata([&](ChunkWriter& w) {
    twoMaterials(w, [&](ChunkWriter& x) {
      x.rawChunk(chunk::MAT_TWO_SIDE, 5);
      x.flag(chunk::MAT_ADDITIVE);
    });
  });
  ReadResult r = readBytes(bytes);
  ASSERT_EQ(r.file.materials.size(), 2u);
  EXPECT_FALSE(r.file.materials[0].two_side);
  EXPECT_FALSE(r.file.materials[0].additive);
  EXPECT_EQ(r.file.materials[1].name, "second");
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "MAT_ENTRY/MAT_TWO_SIDE", "length 5"));
}

// lib3ds asserts (debug) and Assimp fails the whole import on this (§4.3).
TEST(ReaderMalformed, ChildOverrunningItsParentIsClamped) {
  auto bytes = inMdata([&](ChunkWriter& w) {
    twoMaterials(w, [&](ChunkWriter& x) {
      x.open(chunk::MAT_SPECULAR);
      x.color24({1, 2, 3});
      x.closeWithLength(1000);  // far past the material's end
    });
  });
  ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.file.materials.size(), 2u);
  EXPECT_EQ(r.file.materials[0].specular->color_24, (raw::Rgb8{1, 2, 3}));
  EXPECT_EQ(r.file.materials[1].shininess->int_value, 42);
  EXPECT_FALSE(r.diagnostics.hasErrors()) << allDiagnostics(r.diagnostics);
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Warning, "M3DMAGIC/MDATA/MAT_ENTRY/MAT_SPECULAR",
                            "exceeds parent end"));
}

TEST(ReaderMalformed, RootOverrunningTheFileIsClamped) {
  auto bytes = oneMaterial([](ChunkWriter& w) { w.stringChunk(chunk::MAT_NAME, "M"); });
  const auto size = static_cast<uint32_t>(bytes.size());
  bytes[2] = static_cast<uint8_t>((size + 40) & 0xFF);  // root length = file size + 40
  bytes[3] = static_cast<uint8_t>((size + 40) >> 8);
  ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.file.materials.size(), 1u);
  EXPECT_EQ(r.file.materials[0].name, "M");
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Warning, "M3DMAGIC", "exceeds the file size"));
}

// Assimp rejects the whole file over trailing bytes (§4.3).
TEST(ReaderMalformed, TrailingBytesAreIgnored) {
  auto bytes = oneMaterial([](ChunkWriter& w) { w.stringChunk(chunk::MAT_NAME, "M"); });
  for (int i = 0; i < 100; ++i) bytes.push_back(static_cast<uint8_t>(i * 37));
  ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.items().empty()) << allDiagnostics(r.diagnostics);
  EXPECT_EQ(r.file.materials.at(0).name, "M");
}

TEST(ReaderMalformed, CountLargerThanTheBytesAllocatesNothingLarge) {
  auto bytes = inMdata([](ChunkWriter& w) {
    w.open(chunk::NAMED_OBJECT);
    w.str("o");
    w.open(chunk::N_TRI_OBJECT);
    w.open(chunk::POINT_ARRAY);
    w.u16(65535);  // 65535 vertices would need 786420 bytes; 10 are present
    for (int i = 0; i < 10; ++i) w.u8(0);
    w.close();
    w.open(chunk::TEX_VERTS);
    w.u16(60000);
    w.f32(0.5f), w.f32(0.25f);  // one UV
    w.close();
    w.open(chunk::FACE_ARRAY);
    w.u16(40000);
    w.u16(0), w.u16(0), w.u16(0), w.u16(0);  // one face
    w.close();
    w.close();
    w.close();
  });
  ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  const raw::Mesh& m = *r.file.objects.at(0).mesh;
  EXPECT_EQ(m.points.size(), 0u);
  EXPECT_LT(m.points.capacity(), 16u);
  EXPECT_LT(m.uvs.capacity(), 16u);
  EXPECT_LT(m.faces.capacity(), 16u);
  EXPECT_TRUE(m.faces.empty());  // the one face read refers to point 0, which does not exist
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "N_TRI_OBJECT/POINT_ARRAY", "point count 65535"));
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "N_TRI_OBJECT/FACE_ARRAY", "face count 40000"));
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "N_TRI_OBJECT/TEX_VERTS", "UV count 60000"));
}

TEST(ReaderMalformed, FaceIndicesOutOfRangeAreDropped) {
  auto bytes = inMdata([](ChunkWriter& w) {
    w.open(chunk::NAMED_OBJECT);
    w.str("o");
    w.open(chunk::N_TRI_OBJECT);
    w.open(chunk::POINT_ARRAY);
    w.u16(3);
    for (int i = 0; i < 9; ++i) w.f32(static_cast<float>(i));
    w.close();
    w.open(chunk::FACE_ARRAY);
    w.u16(3);
    w.u16(0), w.u16(1), w.u16(2), w.u16(0);
    w.u16(0), w.u16(1), w.u16(3), w.u16(0);  // point 3 does not exist
    w.u16(2), w.u16(1), w.u16(0), w.u16(5);
    w.open(chunk::MSH_MAT_GROUP);
    w.str("G");
    w.u16(4);
    w.u16(2), w.u16(1), w.u16(0), w.u16(9);  // face 9 does not exist; face 1 is dropped
    w.close();
    w.open(chunk::SMOOTH_GROUP);
    w.u32(10), w.u32(20), w.u32(30);
    w.close();
    w.close();
    w.close();
    w.close();
  });
  ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  const raw::Mesh& m = *r.file.objects.at(0).mesh;
  ASSERT_EQ(m.faces.size(), 2u);
  EXPECT_EQ(m.faces[1].a, 2);
  EXPECT_EQ(m.faces[1].flags, 5);
  EXPECT_EQ(m.smoothing, (std::vector<uint32_t>{10, 30}));
  ASSERT_EQ(m.groups.size(), 1u);
  EXPECT_EQ(m.groups[0].faces, (std::vector<uint16_t>{1, 0}));  // old faces 2, 0 renumbered
  EXPECT_TRUE(
      hasDiagnostic(r.diagnostics, Severity::Error, "FACE_ARRAY/MSH_MAT_GROUP", "out of range (3 faces)"));
  EXPECT_TRUE(
      hasDiagnostic(r.diagnostics, Severity::Error, "NAMED_OBJECT/N_TRI_OBJECT", "point index out of range"));
}

TEST(ReaderMalformed, UvCountDifferentFromPointCount) {
  auto mesh = [](uint16_t nuv) {
    return inMdata([nuv](ChunkWriter& w) {
      w.open(chunk::NAMED_OBJECT);
      w.str("o");
      w.open(chunk::N_TRI_OBJECT);
      w.open(chunk::POINT_ARRAY);
      w.u16(2);
      for (int i = 0; i < 6; ++i) w.f32(1.0f);
      w.close();
      w.open(chunk::TEX_VERTS);
      w.u16(nuv);
      for (uint16_t i = 0; i < nuv; ++i) w.f32(0.5f), w.f32(static_cast<float>(i));
      w.close();
      w.close();
      w.close();
    });
  };
  ReadResult more = readBytes(mesh(3));
  EXPECT_EQ(more.file.objects.at(0).mesh->uvs.size(), 2u);  // one UV per point: extra dropped
  EXPECT_EQ(more.file.objects.at(0).mesh->uvs[1], glm::vec2(0.5f, 1.0f));
  EXPECT_TRUE(hasDiagnostic(more.diagnostics, Severity::Warning, "N_TRI_OBJECT", "3 UV(s) for 2 point(s)"));
  ReadResult fewer = readBytes(mesh(1));
  EXPECT_TRUE(fewer.file.objects.at(0).mesh->uvs.empty());  // cannot index by point: dropped
  EXPECT_TRUE(hasDiagnostic(fewer.diagnostics, Severity::Warning, "N_TRI_OBJECT", "1 UV(s) for 2 point(s)"));
}

TEST(ReaderMalformed, SmoothingShorterThanFaces) {
  auto bytes = inMdata([](ChunkWriter& w) {
    w.open(chunk::NAMED_OBJECT);
    w.str("o");
    w.open(chunk::N_TRI_OBJECT);
    w.open(chunk::POINT_ARRAY);
    w.u16(3);
    for (int i = 0; i < 9; ++i) w.f32(0.0f);
    w.close();
    w.open(chunk::FACE_ARRAY);
    w.u16(2);
    for (int k = 0; k < 2; ++k) w.u16(0), w.u16(1), w.u16(2), w.u16(0);
    w.open(chunk::SMOOTH_GROUP);
    w.u32(1);  // one entry for two faces
    w.close();
    w.close();
    w.close();
    w.close();
  });
  ReadResult r = readBytes(bytes);
  EXPECT_TRUE(r.file.objects.at(0).mesh->smoothing.empty());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "FACE_ARRAY/SMOOTH_GROUP",
                            "smoothing groups for 1 face(s), mesh has 2"));
}

TEST(ReaderMalformed, ZeroByteFile) {
  ReadResult r = readBytes({});
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.items().size(), 1u);
  EXPECT_EQ(r.diagnostics.items()[0].severity, Severity::Error);
  EXPECT_NE(r.diagnostics.items()[0].str().find("test.3ds"), std::string::npos);
  EXPECT_NE(r.diagnostics.items()[0].message.find("empty"), std::string::npos);
}

TEST(ReaderMalformed, NotA3dsFile) {
  const std::string text = "solid cube\nfacet normal 0 0 1\n";
  ReadResult r = readBytes(std::vector<uint8_t>(text.begin(), text.end()));
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.items().size(), 1u);
  EXPECT_NE(r.diagnostics.items()[0].message.find("not a 3DS file"), std::string::npos);
}

TEST(ReaderMalformed, ShorterThanAHeader) {
  ReadResult r = readBytes({0x4D, 0x4D, 0x10});
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.diagnostics.hasErrors());
}

TEST(ReaderMalformed, RootLengthBelowSix) {
  ReadResult r = readBytes({0x4D, 0x4D, 0x02, 0, 0, 0, 0xFF, 0xFF});
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "M3DMAGIC", "less than 6"));
}

TEST(ReaderMalformed, ShortLeafPayloads) {
  auto bytes = oneMaterial([](ChunkWriter& w) {
    w.open(chunk::MAT_SHININESS);
    w.open(chunk::INT_PERCENTAGE);
    w.u8(1);  // int16 needs 2 bytes
    w.close();
    w.close();
    w.open(chunk::MAT_DIFFUSE);
    w.open(chunk::COLOR_24);
    w.u8(1), w.u8(2);  // 3 bytes needed
    w.close();
    w.close();
    w.open(chunk::MAT_ACUBIC);
    w.u32(0);  // 12 bytes needed
    w.close();
    w.stringChunk(chunk::MAT_NAME, "still read");
  });
  ReadResult r = readBytes(bytes);
  ASSERT_EQ(r.file.materials.size(), 1u);
  const raw::Material& m = r.file.materials[0];
  EXPECT_EQ(m.name, "still read");
  EXPECT_FALSE(m.shininess);
  EXPECT_FALSE(m.acubic);
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "MAT_SHININESS/INT_PERCENTAGE", "need 2"));
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "MAT_DIFFUSE/COLOR_24", "need 3"));
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "MAT_ACUBIC", "need 12"));
}

// One problem every 6 bytes: the list stays bounded, and says how many were left out.
TEST(ReaderMalformed, DiagnosticsAreBounded) {
  auto bytes = oneMaterial([](ChunkWriter& w) {
    for (int i = 0; i < 5000; ++i)
      w.flag(chunk::MAT_DIFFUSE);  // MAT_DIFFUSE without a colour: a warning each
  });
  ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.diagnostics.items().size(), 1001u);
  EXPECT_NE(r.diagnostics.items().back().message.find("4000 further diagnostic(s) not listed"),
            std::string::npos)
      << r.diagnostics.items().back().str();
}

// Random-looking bytes under a valid root: whatever happens, it ends.
TEST(ReaderMalformed, GarbageUnderAValidRoot) {
  std::vector<uint8_t> bytes = {0x4D, 0x4D, 0, 0, 0, 0};
  uint32_t x = 12345;
  for (int i = 0; i < 4000; ++i) {
    x = x * 1103515245u + 12345u;
    uint8_t b = static_cast<uint8_t>(x >> 24);
    // Sprinkle known ids so that the walk descends.
    if (i % 7 == 0) b = 0x3D;
    if (i % 11 == 0) b = 0xAF;
    bytes.push_back(b);
  }
  const auto n = static_cast<uint32_t>(bytes.size());
  std::memcpy(bytes.data() + 2, &n, 4);
  ReadResult r = readBytes(bytes);
  EXPECT_TRUE(r.ok);
}

// --- truncation sweep -----------------------------------------------------------------------

std::vector<uint8_t> richFile() {
  raw::File f;
  f.root_id = chunk::M3DMAGIC;
  f.m3d_version = 3;
  f.mesh_version = 3;
  f.master_scale = 1.0f;
  f.ambient_light = raw::ColorChunk{};
  f.ambient_light->color_f = raw::RgbF{0.1f, 0.1f, 0.1f};
  raw::Material m;
  m.name = "Mat";
  m.diffuse = raw::ColorChunk{};
  m.diffuse->color_24 = raw::Rgb8{10, 140, 10};
  m.diffuse->lin_color_24 = raw::Rgb8{1, 70, 1};
  m.shininess = raw::Percent{raw::Percent::Kind::Int, 30, 0};
  m.transparency = raw::Percent{raw::Percent::Kind::Float, 0, 0.25f};
  m.two_side = true;
  raw::MapBlock b;
  b.amount = raw::Percent{raw::Percent::Kind::Int, 50, 0};
  b.file = "CHECKER.PNG";
  b.u_scale = 2.0f;
  b.rotation_deg = 30.0f;
  m.maps[0] = b;
  f.materials = {m, m};
  raw::Object o;
  o.name = "Tri";
  raw::Mesh me;
  me.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  me.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  me.faces = {{0, 1, 2, 7}, {1, 3, 2, 7}};
  me.groups = {{"Mat", {1, 0}}};
  me.smoothing = {1, 1};
  me.matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  o.mesh = me;
  f.objects.push_back(o);
  raw::Object l;
  l.name = "L";
  l.light = raw::Light{};
  l.light->multiplier = 1.0f;
  l.light->spot = raw::Light::Spot{};
  f.objects.push_back(l);
  raw::Object c;
  c.name = "C";
  c.camera = raw::Camera{};
  c.camera->near_range = 1;
  f.objects.push_back(c);
  f.keyframer = raw::KeyframerHeader{5, "MAXSCENE", 100};
  return w3ds::write3ds(f);
}

void sweep(const std::vector<uint8_t>& full, const ReadOptions& opt) {
  const ReadResult whole = read3ds(full, "full.3ds", opt);
  ASSERT_TRUE(whole.ok);
  ASSERT_TRUE(whole.diagnostics.items().empty()) << allDiagnostics(whole.diagnostics);
  for (size_t n = 0; n < full.size(); ++n) {
    // A copy of exactly n bytes, so that ASan sees any read past the prefix.
    std::vector<uint8_t> prefix(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
    ReadResult r = read3ds(prefix, "prefix.3ds", opt);
    EXPECT_EQ(r.ok, n >= 6) << n;
    EXPECT_FALSE(r.diagnostics.items().empty()) << n;  // at least "root exceeds the file size"
    for (const auto& d : r.diagnostics.items()) {
      EXPECT_EQ(d.file, "prefix.3ds");
      if (n >= 6) {
        EXPECT_TRUE(d.offset.has_value()) << d.str();
      }
      if (d.offset) {
        EXPECT_LE(*d.offset, n) << d.str();
      }
    }
    EXPECT_LE(r.file.materials.size(), whole.file.materials.size());
    EXPECT_LE(r.file.objects.size(), whole.file.objects.size());
  }
}

TEST(ReaderTruncation, EveryPrefixOfARichFile) { sweep(richFile(), {}); }
TEST(ReaderTruncation, EveryPrefixMaterialsOnly) { sweep(richFile(), ReadOptions::materialsOnly()); }

TEST(ReaderTruncation, EveryPrefixOfAMaterialLibrary) {
  raw::File f;
  f.root_id = chunk::MLIBMAGIC;
  raw::Material m;
  m.name = "lib";
  m.specular = raw::ColorChunk{};
  m.specular->color_f = raw::RgbF{0.9f, 0.9f, 0.9f};
  m.self_ilpct = raw::Percent{raw::Percent::Kind::Int, 20, 0};
  m.acubic = raw::Acubic{};
  f.materials = {m, m, m};
  sweep(w3ds::write3ds(f), {});
}

// Names are bytes from the file: a material called "a\nb" must not split a diagnostic line, in
// the location or in the message, while non-ASCII UTF-8 is shown as it is.
TEST(ReaderMalformed, DiagnosticLinesEscapeControlCharacters) {
  const Diagnostic d{Severity::Warning, "in\tput.3ds", 0x10, "MAT_ENTRY[a\nb]",
                     "texture 'x\r\x7F\x01' not found (caf\xC3\xA9)"};
  EXPECT_EQ(d.str(),
            "in\\x09put.3ds @0x10 in MAT_ENTRY[a\\x0Ab]: warning: texture 'x\\x0D\\x7F\\x01' not found "
            "(caf\xC3\xA9)");
  EXPECT_EQ(escapeControl(std::string_view("\0z", 2)), "\\x00z");
  EXPECT_EQ(escapeControl("plain"), "plain");
}

}  // namespace
}  // namespace p3ds::test
