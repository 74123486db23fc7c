// extras.phong round trip and the scene-material reader's rules (docs/GLTF.md §3, docs/SCENE.md).
#include "schema/phong_json.h"

#include <gtest/gtest.h>

#include <random>

#include "core/diag.h"
#include "model/shading.h"
#include "support/material_checks.h"

namespace p3ds {
namespace {

using nlohmann::json;

TEST(PhongJson, WritesSpecKeys) {
  // docs/GLTF.md §3's keys, with the values of a material worked by hand: glossiness 0.3 → exponent 8.
  Material m;
  m.specular_level = 1.0f;
  m.glossiness = 0.3f;
  TextureMap t;
  t.file = "checker.png";
  t.amount = 0.5f;
  m.map(MapChannel::Diffuse) = t;
  const json j = materialToJson(m);
  for (const char* k : {"version", "shader", "ambient", "diffuse", "specular", "specular_level", "glossiness",
                        "exponent", "soften", "self_illum", "opacity", "two_sided", "maps"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["shader"], "phong");
  EXPECT_NEAR(j["exponent"].get<double>(), 8.0, 1e-4);
  EXPECT_EQ(j["glossiness"].dump(), "0.3");  // shortest float decimal, not 0.30000001192092896
  EXPECT_EQ(j["maps"]["diffuse"]["file"], "checker.png");
  EXPECT_EQ(j["maps"]["diffuse"]["amount"].get<double>(), 0.5);
  for (const char* k : {"file", "amount", "uv_scale", "uv_offset", "uv_rotation_deg", "tiling", "blur"})
    EXPECT_TRUE(j["maps"]["diffuse"].contains(k)) << k;
  EXPECT_EQ(j["maps"]["diffuse"]["tiling"], "wrap");
  EXPECT_FALSE(j.contains("exponent_override"));
}

TEST(PhongJson, RoundTripRandomMaterials) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> u01(0, 1), lvl(0, 9.99f), any(-5, 5);
  for (int i = 0; i < 500; ++i) {
    Material m;
    m.name = i % 3 ? "mat" + std::to_string(i) : "";
    m.shader = i % 2 ? Shader::Blinn : Shader::Phong;
    m.ambient = {u01(rng), u01(rng), u01(rng)};
    m.diffuse = {u01(rng), u01(rng), u01(rng)};
    m.specular = {u01(rng), u01(rng), u01(rng)};
    m.specular_level = lvl(rng);
    m.glossiness = u01(rng);
    if (i % 7 == 0) m.exponent_override = 1.0f + 100.0f * u01(rng);
    m.soften = u01(rng);
    m.k_mode = static_cast<KMode>(i % 3);
    m.k = u01(rng);
    m.self_illum = u01(rng);
    if (i % 5 == 0) {
      // Colour mode: the mono amount has no effect and is not written (it reads back as 0).
      m.self_illum_color = glm::vec3(u01(rng), u01(rng), u01(rng));
      m.self_illum = 0.0f;
    }
    m.opacity = u01(rng);
    m.two_sided = i % 2 == 0;
    m.faceted = i % 3 == 0;
    m.wire = i % 4 == 0;
    for (size_t c = 0; c < kMapChannelCount; ++c) {
      if ((i + static_cast<int>(c)) % 3) continue;
      TextureMap t;
      t.file = "tex" + std::to_string(c) + ".png";
      t.amount = u01(rng);
      t.uv_scale = {any(rng) + 10.0f, any(rng) - 10.0f};
      t.uv_offset = {any(rng), any(rng)};
      t.uv_rotation_deg = 72.0f * any(rng);
      t.tiling = static_cast<Tiling>(c % 3);
      t.blur = u01(rng);
      t.invert = c % 2 == 0;
      t.alpha_source = c % 3 == 0;
      m.maps[c] = t;
    }
    Diagnostics d;
    const json j = materialToJson(m);
    const Material back = materialFromJson(json::parse(j.dump()), d, "m");
    EXPECT_EQ(d.items().size(), 0u) << (d.items().empty() ? "" : d.items()[0].str());
    checks::expectSameMaterial(m, back);
    // And the JSON of the read-back material is the same text.
    EXPECT_EQ(materialToJson(back).dump(), j.dump());
  }
}

TEST(PhongJson, SceneMaterialOfSpecSection7) {
  const json j = json::parse(R"({"shader": "phong", "ambient": [0.1, 0.55, 0.1], "diffuse": [0.1, 0.55, 0.1],
              "specular": [0.9, 0.9, 0.9], "specular_level": 1.0, "glossiness": 0.3,
              "soften": 0.1, "self_illum": 0, "opacity": 1,
              "maps": {"diffuse": {"file": "checker.png", "amount": 1.0}}})");
  Diagnostics d;
  const Material m = materialFromJson(j, d, "materials.green");
  EXPECT_FALSE(d.hasErrors());
  EXPECT_EQ(m.diffuse, glm::vec3(0.1f, 0.55f, 0.1f));
  EXPECT_EQ(m.specular_level, 1.0f);
  EXPECT_EQ(m.glossiness, 0.3f);
  EXPECT_FALSE(m.exponent_override.has_value());
  ASSERT_TRUE(m.map(MapChannel::Diffuse).has_value());
  EXPECT_EQ(m.map(MapChannel::Diffuse)->file, "checker.png");
  EXPECT_EQ(m.map(MapChannel::Diffuse)->uv_scale, glm::vec2(1.0f));
}

TEST(PhongJson, MissingKeysTakeMaxDefaults) {
  Diagnostics d;
  const Material m = materialFromJson(json::object(), d, "materials.x");
  checks::expectSameMaterial(m, Material());
  EXPECT_TRUE(d.items().empty());
}

TEST(PhongJson, ExponentSetDirectly) {
  // Figure 2 drives n directly: an exponent that differs from 2^(10g) becomes the override.
  Diagnostics d;
  const Material m = materialFromJson(json::parse(R"({"exponent": 128})"), d, "m");
  ASSERT_TRUE(m.exponent_override.has_value());
  EXPECT_EQ(*m.exponent_override, 128.0f);
  EXPECT_EQ(prepare(m).n, 128.0);
  // Consistent with glossiness (0.1 → 2): no override.
  const Material m2 = materialFromJson(json::parse(R"({"exponent": 2, "glossiness": 0.1})"), d, "m");
  EXPECT_FALSE(m2.exponent_override.has_value());
  // n = 0 from foreign data: no highlight, warned.
  Diagnostics d3;
  const Material m3 = materialFromJson(json::parse(R"({"exponent": 0, "specular_level": 1})"), d3, "m");
  EXPECT_EQ(m3.specular_level, 0.0f);
  EXPECT_EQ(prepare(m3).path, SpecularPath::None);
  EXPECT_EQ(d3.count(Severity::Warning), 1u);
  EXPECT_EQ(d3.items()[0].where, "m.exponent");
}

TEST(PhongJson, UnknownAndIllTypedKeysAreErrorsNamingThePath) {
  struct Case {
    const char* text;
    const char* where;
  } cases[] = {
      {R"({"glosiness": 0.3})", "materials.green.glosiness"},
      {R"({"glossiness": "high"})", "materials.green.glossiness"},
      {R"({"diffuse": [1, 0]})", "materials.green.diffuse"},
      {R"({"diffuse": [1, "a", 0]})", "materials.green.diffuse.1"},
      {R"({"shader": "metal"})", "materials.green.shader"},
      {R"({"two_sided": 1})", "materials.green.two_sided"},
      {R"({"version": 2})", "materials.green.version"},
      {R"({"maps": {"diffuse": {"file": "a.png", "tile": "wrap"}}})", "materials.green.maps.diffuse.tile"},
      {R"({"maps": {"diffuse": {"file": "a.png", "tiling": "repeat"}}})",
       "materials.green.maps.diffuse.tiling"},
      {R"({"maps": {"ambient": {"file": "a.png"}}})", "materials.green.maps.ambient"},
      {R"({"maps": {"diffuse": {"amount": 1}}})", "materials.green.maps.diffuse.file"},
      {R"({"self_illum": true})", "materials.green.self_illum"},
      {R"({"k_mode": "inside"})", "materials.green.k_mode"},
  };
  for (const Case& c : cases) {
    Diagnostics d;
    materialFromJson(json::parse(c.text), d, "materials.green");
    ASSERT_TRUE(d.hasErrors()) << c.text;
    bool named = false;
    for (const auto& i : d.items()) named = named || (i.severity == Severity::Error && i.where == c.where);
    EXPECT_TRUE(named) << c.text << " → " << d.items()[0].where;
  }
  Diagnostics d;
  materialFromJson(json::array(), d, "materials.green");
  EXPECT_TRUE(d.hasErrors());
}

TEST(PhongJson, Source3dsIsAcceptedAndIgnored) {
  Diagnostics d;
  const Material m =
      materialFromJson(json::parse(R"({"glossiness": 0.5, "source_3ds": {"MAT_SHININESS": 50}})"), d, "m");
  EXPECT_FALSE(d.hasErrors());
  EXPECT_EQ(m.glossiness, 0.5f);
}

TEST(PhongJson, OutOfRangeIsClampedWithAWarning) {
  Diagnostics d;
  const Material m = materialFromJson(
      json::parse(
          R"({"glossiness": 1.5, "opacity": -1, "maps": {"opacity": {"file": "o.png", "amount": 2}}})"),
      d, "mat");
  EXPECT_FALSE(d.hasErrors());
  EXPECT_EQ(m.glossiness, 1.0f);
  EXPECT_EQ(m.opacity, 0.0f);
  EXPECT_EQ(m.map(MapChannel::Opacity)->amount, 1.0f);
  ASSERT_EQ(d.count(Severity::Warning), 3u);
  EXPECT_EQ(d.items()[0].where, "mat.glossiness");
  EXPECT_EQ(d.items()[2].where, "mat.maps.opacity.amount");
}

}  // namespace
}  // namespace p3ds
