// schema/raw_json: every raw field under its chunk name, and back.
#include "schema/raw_json.h"

#include <cmath>
#include <limits>

#include "fixtures.h"

namespace p3ds::test {
namespace {

using nlohmann::json;

raw::Material sampleMaterial() {
  raw::Material m;
  m.name = "Green";
  m.diffuse = raw::ColorChunk{};
  m.diffuse->color_24 = raw::Rgb8{25, 140, 25};
  m.diffuse->lin_color_f = raw::RgbF{0.25f, 0.5f, 0.125f};
  m.shin2pct = raw::Percent{raw::Percent::Kind::Int, 30, 0};
  m.transparency = raw::Percent{raw::Percent::Kind::Float, 0, 0.25f};
  m.shininess = raw::Percent{raw::Percent::Kind::Float, 0, 0.1f};
  m.wire_size = 1.0f;
  m.shading = 3;
  m.two_side = true;
  m.phongsoft = true;
  m.acubic = raw::Acubic{0, 1, 9, 128, 2};
  raw::MapBlock t;
  t.amount = raw::Percent{raw::Percent::Kind::Int, 50, 0};
  t.file = "CHECKER.PNG";
  t.tiling = 0x2;
  t.u_scale = 2.0f;
  t.v_offset = -0.5f;
  t.rotation_deg = 30.0f;
  t.col1 = raw::Rgb8{1, 2, 3};
  m.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = t;
  raw::MapBlock b;
  b.amount = raw::Percent{raw::Percent::Kind::Float, 0, 0.75f};
  b.bump_percent = 77;
  b.blur_old = 2.0f;
  b.tiling_old = 1;
  m.masks[static_cast<size_t>(raw::MapSlot::Bump)] = b;
  return m;
}

TEST(RawJson, MaterialKeyedByChunkName) {
  const json j = rawMaterialToJson(sampleMaterial());
  EXPECT_EQ(j["MAT_NAME"], "Green");
  EXPECT_EQ(j["MAT_DIFFUSE"], json::parse(R"({"COLOR_24":[25,140,25],"LIN_COLOR_F":[0.25,0.5,0.125]})"));
  EXPECT_EQ(j["MAT_SHIN2PCT"], json::parse(R"({"kind":"int","value":30})"));
  EXPECT_EQ(j["MAT_TRANSPARENCY"], json::parse(R"({"kind":"float","value":0.25})"));
  EXPECT_EQ(j["MAT_SHININESS"]["value"].get<double>(), 0.1);  // shortest decimal of 0.1f
  EXPECT_EQ(j["MAT_WIRESIZE"], 1.0);
  EXPECT_EQ(j["MAT_SHADING"], 3);
  EXPECT_EQ(j["MAT_TWO_SIDE"], true);
  EXPECT_EQ(j["MAT_PHONGSOFT"], true);
  EXPECT_FALSE(j.contains("MAT_WIRE"));
  EXPECT_FALSE(j.contains("MAT_AMBIENT"));
  EXPECT_EQ(j["MAT_ACUBIC"],
            json::parse(R"({"shade":0,"antialias":1,"flags":9,"map_size":128,"nth_frame":2})"));
  EXPECT_EQ(j["MAT_TEXMAP"],
            json::parse(R"({"INT_PERCENTAGE":50,"MAT_MAPNAME":"CHECKER.PNG","MAT_MAP_TILING":2,
      "MAT_MAP_USCALE":2.0,"MAT_MAP_VOFFSET":-0.5,"MAT_MAP_ANG":30.0,"MAT_MAP_COL1":[1,2,3]})"));
  EXPECT_EQ(
      j["MAT_BUMPMASK"],
      json::parse(
          R"({"FLOAT_PERCENTAGE":0.75,"MAT_BUMP_PERCENT":77,"MAT_MAP_TEXBLUR_OLD":2.0,"MAT_MAP_TILINGOLD":1})"));
  EXPECT_EQ(j.size(), 12u);  // the 12 keys above
}

TEST(RawJson, RoundTripsAndRejectsUnknownKeys) {
  const json j = rawMaterialToJson(sampleMaterial());
  raw::Material back;
  std::string err;
  ASSERT_TRUE(rawMaterialFromJson(j, back, err)) << err;
  EXPECT_EQ(back.name, "Green");
  EXPECT_EQ(back.diffuse->lin_color_f, (raw::RgbF{0.25f, 0.5f, 0.125f}));
  EXPECT_EQ(back.shininess->float_value, 0.1f);
  EXPECT_EQ(back.mask(raw::MapSlot::Bump)->bump_percent, 77);
  EXPECT_EQ(back.mask(raw::MapSlot::Bump)->chunk_id, chunk::MAT_BUMPMASK);
  EXPECT_EQ(back.map(raw::MapSlot::Texture1)->rotation_deg, 30.0f);
  EXPECT_TRUE(back.two_side && back.phongsoft && !back.wire);
  EXPECT_EQ(rawMaterialToJson(back), j);

  json bad = j;
  bad["MAT_BOGUS"] = 1;
  EXPECT_FALSE(rawMaterialFromJson(bad, back, err));
  EXPECT_NE(err.find("MAT_BOGUS"), std::string::npos);
  bad = j;
  bad["MAT_TEXMAP"]["MAT_MAP_USCALE"] = "two";
  EXPECT_FALSE(rawMaterialFromJson(bad, back, err));
  EXPECT_NE(err.find("MAT_TEXMAP.MAT_MAP_USCALE"), std::string::npos);
  bad = j;
  bad["MAT_SHIN2PCT"] = json::parse(R"({"kind":"int","value":70000})");
  EXPECT_FALSE(rawMaterialFromJson(bad, back, err));
}

TEST(RawJson, NonFiniteFloatsAreStrings) {
  raw::Material m;
  m.wire_size = std::numeric_limits<float>::infinity();
  m.diffuse = raw::ColorChunk{};
  m.diffuse->color_f = raw::RgbF{std::nanf(""), 0.0f, -std::numeric_limits<float>::infinity()};
  const json j = rawMaterialToJson(m);
  EXPECT_EQ(j["MAT_WIRESIZE"], "inf");
  EXPECT_EQ(j["MAT_DIFFUSE"]["COLOR_F"], json::parse(R"(["nan",0.0,"-inf"])"));
  EXPECT_NO_THROW((void)j.dump());
  raw::Material back;
  std::string err;
  ASSERT_TRUE(rawMaterialFromJson(j, back, err)) << err;
  EXPECT_TRUE(std::isinf(*back.wire_size));
  EXPECT_TRUE(std::isnan((*back.diffuse->color_f)[0]));
}

TEST(RawJson, FileSummary) {
  raw::File f;
  f.root_id = chunk::M3DMAGIC;
  f.size = 1234;
  f.m3d_version = 3;
  f.master_scale = 1.0f;
  f.materials.resize(2);
  raw::Object o;
  o.name = "Box";
  o.flags = 1;
  o.mesh = raw::Mesh{};
  o.mesh->points.resize(8);
  o.mesh->faces.resize(12);
  o.mesh->groups = {{"A", {0, 1, 2}}, {"B", {5}}};
  f.objects.push_back(o);
  raw::Object l;
  l.name = "Sun";
  l.light = raw::Light{};
  l.light->multiplier = 2.0f;
  l.light->off = true;
  f.objects.push_back(l);
  f.keyframer = raw::KeyframerHeader{5, "MAXSCENE", 100};
  const json j = rawFileSummaryToJson(f);
  EXPECT_EQ(j["root"], "M3DMAGIC");
  EXPECT_EQ(j["size"], 1234);
  EXPECT_EQ(j["M3D_VERSION"], 3);
  EXPECT_FALSE(j.contains("MESH_VERSION"));
  EXPECT_EQ(j["material_count"], 2);
  EXPECT_EQ(j["objects"][0]["name"], "Box");
  EXPECT_EQ(j["objects"][0]["flags"], json::parse(R"(["OBJ_HIDDEN"])"));
  EXPECT_EQ(j["objects"][0]["mesh"]["points"], 8);
  EXPECT_EQ(j["objects"][0]["mesh"]["faces"], 12);
  EXPECT_EQ(j["objects"][0]["mesh"]["groups"][0], json::parse(R"({"material":"A","faces":3})"));
  EXPECT_EQ(j["objects"][1]["light"]["DL_MULTIPLIER"], 2.0);
  EXPECT_EQ(j["objects"][1]["light"]["DL_OFF"], true);
  EXPECT_EQ(j["KFHDR"]["name"], "MAXSCENE");
  EXPECT_EQ(j["writer"], "3ds Max");
  f.keyframer.reset();
  EXPECT_EQ(writerHint(f), "unknown (no keyframer header)");
}

}  // namespace
}  // namespace p3ds::test

namespace p3ds::test {
namespace {

// Names are bytes: a Latin-1 (3D Studio-era code page) name and a UTF-8 name cut mid-sequence
// must give valid UTF-8 JSON, so that dump() does not throw (found by the fuzz helper's
// mutation test, tests/fuzz/regressions/dump_json_latin1_material_name.3ds).
TEST(RawJson, NamesAreMadeValidUtf8) {
  EXPECT_EQ(jsonText("plain"), "plain");
  EXPECT_EQ(jsonText("Mat\xE9riau"), "Mat\xC3\xA9riau");            // Latin-1 é → U+00E9
  EXPECT_EQ(jsonText("Mat\xC3\xA9riau"), "Mat\xC3\xA9riau");        // valid UTF-8 kept
  EXPECT_EQ(jsonText("cut\xC3"), "cut\xC3\x83");                    // lone lead byte → U+00C3
  EXPECT_EQ(jsonText("\xED\xA0\x80"), "\xC3\xAD\xC2\xA0\xC2\x80");  // a surrogate is not UTF-8
  raw::Material m;
  m.name = "Mat\xE9riau";
  raw::MapBlock b;
  b.file = "\xFF\xFE.PNG";
  m.maps[0] = b;
  const nlohmann::json j = rawMaterialToJson(m);
  EXPECT_NO_THROW((void)j.dump());
  EXPECT_EQ(j["MAT_NAME"], "Mat\xC3\xA9riau");
  EXPECT_EQ(j["MAT_TEXMAP"]["MAT_MAPNAME"], "\xC3\xBF\xC3\xBE.PNG");
  raw::Material back;
  std::string err;
  ASSERT_TRUE(rawMaterialFromJson(j, back, err)) << err;
  EXPECT_EQ(rawMaterialToJson(back), j);
}

}  // namespace
}  // namespace p3ds::test
