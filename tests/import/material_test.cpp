// raw → canonical material (import/material.h): the colour-chunk precedence and every field of
// the MAT_ENTRY table (docs/FORMAT_3DS.md) onto the canonical material. Expected values come
// from the 3ds Max SDK defaults and ranges (docs/MODEL.md §4) and hand algebra.
#include "import/material.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/diag.h"
#include "model/shading.h"

namespace p3ds {
namespace {

raw::Percent ipct(int16_t v) {
  raw::Percent p;
  p.kind = raw::Percent::Kind::Int;
  p.int_value = v;
  return p;
}
raw::Percent fpct(float v) {
  raw::Percent p;
  p.kind = raw::Percent::Kind::Float;
  p.float_value = v;
  return p;
}
raw::ColorChunk c24(uint8_t r, uint8_t g, uint8_t b) {
  raw::ColorChunk c;
  c.color_24 = raw::Rgb8{r, g, b};
  return c;
}

bool hasWarning(const Diagnostics& d, const std::string& where_part) {
  for (const auto& i : d.items())
    if (i.severity == Severity::Warning && i.where.find(where_part) != std::string::npos) return true;
  return false;
}

TEST(ImportColor, ResolvedOrder) {
  raw::ColorChunk c;
  EXPECT_FALSE(resolvedColor(c));
  EXPECT_TRUE(c.empty());
  c.color_24 = raw::Rgb8{255, 0, 51};
  EXPECT_EQ(resolvedColor(c), (raw::RgbF{1.0f, 0.0f, 0.2f}));
  c.color_f = raw::RgbF{0.1f, 0.2f, 0.3f};  // display float over display byte
  EXPECT_EQ(resolvedColor(c), (raw::RgbF{0.1f, 0.2f, 0.3f}));
  c.lin_color_24 = raw::Rgb8{0, 255, 0};  // any linear over any display
  EXPECT_EQ(resolvedColor(c), (raw::RgbF{0.0f, 1.0f, 0.0f}));
  c.lin_color_f = raw::RgbF{0.7f, 0.6f, 0.5f};  // linear float over linear byte
  EXPECT_EQ(resolvedColor(c), (raw::RgbF{0.7f, 0.6f, 0.5f}));
}

TEST(Mapping, EmptyRawMaterialGivesDefaultsWithSoftenZero) {
  // A MAT_ENTRY with only a name: 3ds Max defaults, except soften = 0 (no MAT_PHONGSOFT).
  raw::Material r;
  r.name = "bare";
  Diagnostics d;
  const Material m = mapMaterial(r, d);
  const Material def;
  EXPECT_EQ(m.name, "bare");
  EXPECT_EQ(m.ambient, def.ambient);
  EXPECT_EQ(m.diffuse, def.diffuse);
  EXPECT_EQ(m.specular, def.specular);
  EXPECT_EQ(m.glossiness, def.glossiness);
  EXPECT_EQ(m.specular_level, 0.0f);
  EXPECT_EQ(m.soften, 0.0f);
  EXPECT_EQ(m.opacity, 1.0f);
  EXPECT_EQ(d.count(Severity::Warning), 0u);
}

TEST(Mapping, EveryFieldTable) {
  raw::Material r;
  r.name = "MAT1";
  r.offset = 0x40;
  r.ambient = c24(10, 20, 30);
  r.ambient->lin_color_24 = raw::Rgb8{40, 50, 60};  // linear wins over display
  r.diffuse = c24(255, 0, 51);
  r.specular = raw::ColorChunk{};
  r.specular->color_f = raw::RgbF{0.5f, 0.6f, 0.7f};
  r.shininess = ipct(40);        // glossiness 0.40 (not an exponent)
  r.shin2pct = ipct(250);        // level 2.5
  r.transparency = fpct(0.25f);  // FLOAT pct is a fraction: opacity 0.75
  r.self_ilpct = ipct(10);       // 0.10
  r.two_side = true;
  r.phongsoft = true;  // soften 0.6
  r.shading = 1;       // flat → faceted Phong
  raw::MapBlock tex;
  tex.chunk_id = chunk::MAT_TEXMAP;
  tex.amount = ipct(80);
  tex.file = "CHECKER.PNG";
  tex.tiling = 0x0002 | 0x0008;  // mirror + invert
  tex.u_scale = 2.0f;
  tex.v_scale = 3.0f;
  tex.u_offset = 0.25f;
  tex.v_offset = 0.5f;       // V offset in the file is −(3ds Max's V offset)
  tex.rotation_deg = 30.0f;  // the file stores −W
  tex.blur = 0.2f;
  r.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = tex;
  raw::MapBlock shin;
  shin.amount = fpct(0.5f);
  shin.file = "spec.tga";
  shin.tiling = 0x0010;  // no wrap → Clamp
  r.maps[static_cast<size_t>(raw::MapSlot::Shininess)] = shin;
  raw::MapBlock bump;
  bump.amount = ipct(100);
  bump.file = "b.gif";
  bump.tiling = 0x0001 | 0x0010;  // decal + no-wrap → Clamp
  r.maps[static_cast<size_t>(raw::MapSlot::Bump)] = bump;

  Diagnostics d("t.3ds");
  const Material m = mapMaterial(r, d);
  EXPECT_EQ(m.name, "MAT1");
  EXPECT_NEAR(m.ambient.x, 40.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(m.ambient.z, 60.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(m.diffuse.x, 1.0f, 1e-6f);
  EXPECT_NEAR(m.diffuse.z, 0.2f, 1e-6f);
  EXPECT_EQ(m.specular, glm::vec3(0.5f, 0.6f, 0.7f));
  EXPECT_FLOAT_EQ(m.glossiness, 0.40f);
  EXPECT_FLOAT_EQ(m.specular_level, 2.5f);
  EXPECT_FLOAT_EQ(m.opacity, 0.75f);
  EXPECT_FLOAT_EQ(m.self_illum, 0.10f);
  EXPECT_FALSE(m.self_illum_color.has_value());
  EXPECT_TRUE(m.two_sided);
  EXPECT_FLOAT_EQ(m.soften, 0.6f);
  EXPECT_EQ(m.shader, Shader::Phong);
  EXPECT_TRUE(m.faceted);
  // n = 2^(10·0.4) = 16.
  EXPECT_NEAR(specularExponent(m), 16.0, 1e-4);

  const auto& t = m.map(MapChannel::Diffuse);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->file, "CHECKER.PNG");
  EXPECT_FLOAT_EQ(t->amount, 0.8f);
  EXPECT_EQ(t->tiling, Tiling::Mirror);
  EXPECT_TRUE(t->invert);
  EXPECT_EQ(t->uv_scale, glm::vec2(2.0f, 3.0f));
  EXPECT_EQ(t->uv_offset, glm::vec2(0.25f, -0.5f));
  EXPECT_EQ(t->uv_rotation_deg, -30.0f);
  EXPECT_FLOAT_EQ(t->blur, 0.2f);
  // The shininess map lands on the specular level channel, not glossiness.
  EXPECT_FALSE(m.map(MapChannel::Glossiness).has_value());
  const auto& s = m.map(MapChannel::SpecularLevel);
  ASSERT_TRUE(s.has_value());
  EXPECT_FLOAT_EQ(s->amount, 0.5f);
  EXPECT_EQ(s->tiling, Tiling::Clamp);
  ASSERT_TRUE(m.map(MapChannel::Bump).has_value());
  EXPECT_EQ(m.map(MapChannel::Bump)->tiling, Tiling::Clamp);
  // Diagnostics carry the file, the material's offset and its chunk path.
  for (const auto& i : d.items()) {
    EXPECT_EQ(i.file, "t.3ds");
    EXPECT_EQ(i.where.rfind("MAT_ENTRY[MAT1]", 0), 0u) << i.where;
  }
}

TEST(Mapping, ShadingValues) {
  // 0 wire → Phong + wire (warned); 1 flat → faceted; 2 Gouraud → Phong (warned);
  // 3 Phong; 4 metal → Phong (warned); 7 unknown → Phong (warned).
  struct Case {
    int16_t v;
    bool faceted, wire, warned;
  } cases[] = {{0, false, true, true},   {1, true, false, false}, {2, false, false, true},
               {3, false, false, false}, {4, false, false, true}, {7, false, false, true}};
  for (const Case& c : cases) {
    raw::Material r;
    r.name = "s";
    r.shading = c.v;
    Diagnostics d;
    const Material m = mapMaterial(r, d);
    EXPECT_EQ(m.shader, Shader::Phong) << c.v;
    EXPECT_EQ(m.faceted, c.faceted) << c.v;
    EXPECT_EQ(m.wire, c.wire) << c.v;
    EXPECT_EQ(hasWarning(d, "MAT_SHADING"), c.warned) << c.v;
  }
}

TEST(Mapping, OutOfRangeAndOddValuesWarn) {
  raw::Material r;
  r.name = "odd";
  r.shininess = ipct(150);     // → 1.0, warned
  r.shin2pct = ipct(1200);     // → 9.99, warned
  r.transparency = ipct(-20);  // → 0 → opacity 1, warned
  r.self_illum = true;         // legacy flag, no pct → 1.0, warned
  r.diffuse = raw::ColorChunk{};
  r.diffuse->color_f = raw::RgbF{1.5f, std::nanf(""), -0.25f};
  raw::MapBlock b;
  b.file = "x.png";           // no amount → 100 %, warned
  b.u_scale = 0.0f;           // → 1, warned
  b.rotation_deg = INFINITY;  // → 0, warned
  r.maps[static_cast<size_t>(raw::MapSlot::Specular)] = b;
  raw::MapBlock nofile;
  nofile.amount = ipct(50);
  r.maps[static_cast<size_t>(raw::MapSlot::Opacity)] = nofile;  // no file → dropped, warned
  r.masks[0] = raw::MapBlock{};                                 // masks: warned
  Diagnostics d;
  const Material m = mapMaterial(r, d);
  EXPECT_EQ(m.glossiness, 1.0f);
  EXPECT_FLOAT_EQ(m.specular_level, 9.99f);
  EXPECT_EQ(m.opacity, 1.0f);
  EXPECT_EQ(m.self_illum, 1.0f);
  EXPECT_EQ(m.diffuse.x, 1.0f);
  EXPECT_EQ(m.diffuse.y, Material().diffuse.y);
  EXPECT_EQ(m.diffuse.z, 0.0f);
  ASSERT_TRUE(m.map(MapChannel::Specular).has_value());
  EXPECT_EQ(m.map(MapChannel::Specular)->amount, 1.0f);
  EXPECT_EQ(m.map(MapChannel::Specular)->uv_scale.x, 1.0f);
  EXPECT_EQ(m.map(MapChannel::Specular)->uv_rotation_deg, 0.0f);
  EXPECT_FALSE(m.map(MapChannel::Opacity).has_value());
  for (const char* w : {"MAT_SHININESS", "MAT_SHIN2PCT", "MAT_TRANSPARENCY", "MAT_SELF_ILLUM", "MAT_DIFFUSE",
                        "MAT_SPECMAP", "MAT_MAP_USCALE", "MAT_MAP_ANG", "MAT_OPACMAP", "mask"})
    EXPECT_TRUE(hasWarning(d, w)) << w;
  // sanitizeMaterial finds nothing left to fix.
  Diagnostics d2;
  sanitizeMaterial(m, d2, "x");
  EXPECT_EQ(d2.count(Severity::Warning), 0u);
}

TEST(Mapping, FloatPercentIsAFraction) {
  // FLOAT_PERCENTAGE 0.4 is 40 %, not 0.4 %.
  raw::Material r;
  r.name = "f";
  r.shininess = fpct(0.4f);
  r.shin2pct = fpct(1.5f);
  Diagnostics d;
  const Material m = mapMaterial(r, d);
  EXPECT_FLOAT_EQ(m.glossiness, 0.4f);
  EXPECT_FLOAT_EQ(m.specular_level, 1.5f);
}

}  // namespace
}  // namespace p3ds
