// The bundled samples (samples/make_samples.cpp → BUILD/samples) read back as samples/README.md
// describes them. Skipped when they were not generated.
#include <filesystem>

#include "fixtures.h"
#include "import/material.h"

namespace p3ds::test {
namespace {

namespace fs = std::filesystem;

#ifdef P3DS_SAMPLES_DIR
const fs::path kSamples = P3DS_SAMPLES_DIR;
#else
const fs::path kSamples;
#endif

const raw::Material* byName(const raw::File& f, const std::string& n) {
  for (const auto& m : f.materials)
    if (m.name == n) return &m;
  return nullptr;
}

TEST(Samples, PhongScene) {
  const fs::path p = kSamples / "phong_scene.3ds";
  if (kSamples.empty() || !fs::exists(p)) GTEST_SKIP() << "samples not generated at " << p;
  ReadResult r = read3dsFile(p);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.items().empty()) << allDiagnostics(r.diagnostics);
  const raw::File& f = r.file;
  EXPECT_EQ(f.ambient_light->color_f, (raw::RgbF{0.15f, 0.15f, 0.15f}));
  ASSERT_EQ(f.materials.size(), 5u);
  const raw::Material* green = byName(f, "GREEN PHONG");
  ASSERT_TRUE(green);
  EXPECT_EQ(green->diffuse->color_24, (raw::Rgb8{26, 140, 26}));
  EXPECT_EQ(green->shin2pct->int_value, 100);
  EXPECT_EQ(green->shininess->int_value, 30);
  EXPECT_TRUE(green->phongsoft);
  const raw::Material* checker = byName(f, "CHECKER");
  ASSERT_TRUE(checker && checker->map(raw::MapSlot::Texture1));
  EXPECT_EQ(checker->map(raw::MapSlot::Texture1)->file, "CHECKER.PNG");
  EXPECT_EQ(checker->map(raw::MapSlot::Texture1)->u_scale, 2.0f);
  EXPECT_EQ(checker->map(raw::MapSlot::Texture1)->rotation_deg, 30.0f);
  const raw::Material* glass = byName(f, "GLASS");
  ASSERT_TRUE(glass);
  EXPECT_EQ(glass->transparency->kind, raw::Percent::Kind::Float);
  EXPECT_DOUBLE_EQ(glass->transparency->fraction(), 0.5);
  EXPECT_TRUE(glass->two_side);
  EXPECT_EQ(resolvedColor(*glass->diffuse), (raw::RgbF{100 / 255.0f, 150 / 255.0f, 225 / 255.0f}));
  EXPECT_EQ(byName(f, "LAMP")->self_ilpct->int_value, 80);
  EXPECT_EQ(byName(f, "METAL")->shading, 4);
  size_t meshes = 0, lights = 0, cameras = 0;
  for (const auto& o : f.objects)
    meshes += o.mesh.has_value(), lights += o.light.has_value(), cameras += o.camera.has_value();
  EXPECT_EQ(meshes, 4u);
  EXPECT_EQ(lights, 2u);
  EXPECT_EQ(cameras, 1u);
  const raw::Mesh& box = *f.objects.at(1).mesh;
  EXPECT_EQ(box.faces.size(), 12u);
  EXPECT_EQ(box.groups.at(0).faces, (std::vector<uint16_t>{9, 8, 5, 4, 1, 0}));
  EXPECT_EQ(box.smoothing.at(11), 1u << 5);
  EXPECT_EQ(f.keyframer->name, "PHONG3DS");
}

TEST(Samples, MaterialLibraryAndOldFormat) {
  const fs::path mli = kSamples / "materials.mli", old = kSamples / "old_format.3ds";
  if (kSamples.empty() || !fs::exists(mli) || !fs::exists(old))
    GTEST_SKIP() << "samples not generated in " << kSamples;
  ReadResult r = read3dsFile(mli);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.file.root_id, chunk::MLIBMAGIC);
  EXPECT_EQ(r.file.materials.size(), 17u);
  EXPECT_EQ(byName(r.file, "LEVEL 500")->shin2pct->int_value, 500);
  EXPECT_EQ(byName(r.file, "GLOSS 75")->shininess->int_value, 75);
  ReadResult o = read3dsFile(old);
  ASSERT_TRUE(o.ok);
  const raw::Material& m = o.file.materials.at(0);
  EXPECT_TRUE(m.decal);
  EXPECT_EQ(m.map(raw::MapSlot::Texture1)->tiling_old, 1);
  EXPECT_EQ(m.map(raw::MapSlot::Bump)->bump_percent, 80);
  EXPECT_EQ(m.mask(raw::MapSlot::Opacity)->file, "STONEMSK.GIF");
  EXPECT_EQ(o.file.m3d_version, 2u);
  EXPECT_FALSE(o.file.keyframer);
}

}  // namespace
}  // namespace p3ds::test
