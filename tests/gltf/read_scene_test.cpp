// Reading glTF for the previewer (gltf/gltf_reader.h): our writer's output round-trips to the same
// triangles; a sphere with a given roughness renders with the glTF BRDF in closed form; --brdf's
// choice of law; an Assimp-written file renders; bad files are one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "converters/3ds2gltf/convert.h"
#include "fixtures.h"
#include "gltf/gltf_reader.h"
#include "gltf/gltf_writer.h"
#include "model/gltf_brdf.h"
#include "reader/reader.h"
#include "scene/default_view.h"
#include "scene/from3ds.h"
#include "scene/instances.h"
#include "scene/mesh_shapes.h"
#include "tracer/render.h"

namespace fs = std::filesystem;

namespace p3ds {
namespace {

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("p3ds_read_scene_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Every triangle as its three world positions, rotated so the smallest vertex comes first (the
// winding is kept), rounded to 1e-4, sorted: equal lists ⇔ the same triangles, the same way round.
using Tri = std::array<std::array<long, 3>, 3>;
std::vector<Tri> triangles(const Scene& s, bool zup_to_yup) {
  std::vector<Tri> out;
  for (const TriMesh& m : s.meshes)
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
      Tri t;
      for (int k = 0; k < 3; ++k) {
        glm::vec3 p = m.positions[m.indices[i + static_cast<size_t>(k)]];
        if (zup_to_yup) p = glm::vec3(p.x, p.z, -p.y);
        for (int c = 0; c < 3; ++c)
          t[static_cast<size_t>(k)][static_cast<size_t>(c)] = std::lround(p[c] * 1e4f);
      }
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      out.push_back(t);
    }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GltfReadScene, OurWriterRoundTripsTheTriangles) {
  const fs::path dir = tempDir("roundtrip");
  for (const auto& [name, file] : fixtures::all()) {
    const fs::path in = dir / name;
    fixtures::writeBytes(in, w3ds::write3ds(file));
    for (const char* ext : {".gltf", ".glb"}) {
      const fs::path out = dir / (in.stem().string() + ext);
      const ConvertResult cr = convertFile(in, out, ConvertOptions{});
      ASSERT_EQ(cr.code, kExitOk) << name << ": " << cr.error;
      Diagnostics d3(in.string()), dg(out.string());
      const ReadResult rr = read3dsFile(in);
      ASSERT_TRUE(rr.ok) << name;
      const From3dsResult fr = sceneFrom3ds(rr.file, d3);
      Scene g;
      ASSERT_TRUE(readGltfScene(out, GltfLaw::Phong, g, dg)) << name << ext;
      EXPECT_FALSE(dg.hasErrors());
      // The .3ds as drawn at its first frame (its keyframer's instances placed; as stored without one).
      const Scene drawn = sceneAtFrame(fr.scene, fr.scene.first_frame);
      const std::vector<Tri> a = triangles(drawn, drawn.up_axis == UpAxis::Z), b = triangles(g, false);
      if (a.empty()) continue;  // a material library: no geometry to compare
      EXPECT_EQ(a, b) << name << ext;
      // extras.phong came back as the Phong material (the default law), in order.
      ASSERT_EQ(g.materials.size(), fr.scene.materials.size()) << name;
      for (size_t i = 0; i < g.materials.size(); ++i) {
        EXPECT_FALSE(g.materials[i].gltf.has_value());
        EXPECT_EQ(g.materials[i].diffuse, fr.scene.materials[i].diffuse);
        EXPECT_EQ(g.materials[i].glossiness, fr.scene.materials[i].glossiness);
      }
    }
  }
  fs::remove_all(dir);
}

// A unit sphere (a fine UV mesh) written as a .gltf by hand: perspective camera at (0, 0, 4)
// looking down −Z, a directional light rotated 30° about Y with intensity 3, one material.
void writeSphereGltf(const fs::path& file, float roughness, float metallic) {
  const TriMesh s = uvSphereMesh(glm::vec3(0.0f), 1.0f, 192, 384);
  std::vector<char> bin;
  auto put = [&](const void* p, size_t n) {
    bin.insert(bin.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
  };
  put(s.positions.data(), s.positions.size() * 12);
  put(s.normals.data(), s.normals.size() * 12);
  put(s.indices.data(), s.indices.size() * 4);
  const fs::path binf = file.parent_path() / (file.stem().string() + ".bin");
  std::ofstream(binf, std::ios::binary).write(bin.data(), static_cast<std::streamsize>(bin.size()));
  const size_t nv = s.positions.size(), ni = s.indices.size();
  const double q = std::sin(15.0 * kPi / 180.0), w = std::cos(15.0 * kPi / 180.0);
  char json[4096];
  std::snprintf(
      json, sizeof json,
      R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_specular","KHR_lights_punctual"],
"extensions":{"KHR_lights_punctual":{"lights":[{"type":"directional","color":[1,1,1],"intensity":3}]}},
"scene":0,"scenes":[{"nodes":[0,1,2]}],
"nodes":[{"mesh":0},{"camera":0,"translation":[0,0,4]},
{"rotation":[0,%.17g,0,%.17g],"extensions":{"KHR_lights_punctual":{"light":0}}}],
"cameras":[{"type":"perspective","perspective":{"yfov":0.6,"aspectRatio":1,"znear":0.1}}],
"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.8,0.3,0.2,1],"metallicFactor":%g,"roughnessFactor":%g},
"extensions":{"KHR_materials_specular":{"specularFactor":0.7,"specularColorFactor":[1,0.9,0.8]}}}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"indices":2,"material":0}]}],
"buffers":[{"uri":"%s","byteLength":%zu}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":%zu},{"buffer":0,"byteOffset":%zu,"byteLength":%zu},
{"buffer":0,"byteOffset":%zu,"byteLength":%zu}],
"accessors":[{"bufferView":0,"componentType":5126,"count":%zu,"type":"VEC3","min":[-1,-1,-1],"max":[1,1,1]},
{"bufferView":1,"componentType":5126,"count":%zu,"type":"VEC3"},
{"bufferView":2,"componentType":5125,"count":%zu,"type":"SCALAR"}]})",
      q, w, static_cast<double>(metallic), static_cast<double>(roughness), binf.filename().c_str(),
      bin.size(), nv * 12, nv * 12, nv * 12, 2 * nv * 12, ni * 4, nv, nv, ni);
  std::ofstream(file) << json;
}

TEST(GltfReadScene, SphereRendersTheBrdfInClosedForm) {
  const fs::path dir = tempDir("sphere");
  for (float roughness : {0.3f, 0.6f})
    for (float metallic : {0.0f, 1.0f}) {
      const fs::path f = dir / "sphere.gltf";
      writeSphereGltf(f, roughness, metallic);
      Scene scene;
      Diagnostics diag(f.string());
      ASSERT_TRUE(readGltfScene(f, GltfLaw::Phong, scene, diag))
          << (diag.items().empty() ? "" : diag.items()[0].str());
      ASSERT_TRUE(scene.has_camera);
      ASSERT_EQ(scene.lights.size(), 1u);
      ASSERT_EQ(scene.materials.size(), 1u);
      ASSERT_TRUE(scene.materials[0].gltf.has_value());
      scene.image.width = scene.image.height = 64;
      scene.image.spp = 1;  // each pixel's centre exactly
      scene.shadows = false;
      for (bool exact : {false, true}) {
        RenderOptions opt;
        opt.threads = 1;
        opt.exact_shading = exact;
        RenderResult rr;
        ASSERT_TRUE(render(scene, opt, rr, diag));
        // Closed form: the pinhole ray of docs/SCENE.md, the analytic unit sphere, the BRDF of
        // model/gltf_brdf.h, radiance = intensity · f · (N·L) (the light's colour is intensity/π in
        // the tracer's unit, times π), encoded with the sRGB curve.
        const GltfBrdfParams p = gltfBrdfParams(*scene.materials[0].gltf);
        const double th = 30.0 * kPi / 180.0;
        const glm::dvec3 L(std::sin(th), 0.0, std::cos(th));  // toward the light: −(−sin, 0, −cos)
        const double t = std::tan(0.3);
        double worst = 0.0;
        int compared = 0;
        for (int y = 0; y < 64; ++y)
          for (int x = 0; x < 64; ++x) {
            const glm::dvec3 d = glm::normalize(
                glm::dvec3((2.0 * (x + 0.5) / 64 - 1.0) * t, (1.0 - 2.0 * (y + 0.5) / 64) * t, -1.0));
            const glm::dvec3 o(0, 0, 4);
            const double b = glm::dot(o, d), disc = b * b - (glm::dot(o, o) - 1.0);
            if (disc < 0.05) continue;  // off the sphere or at its silhouette (the mesh's edge differs)
            const glm::dvec3 N = o + (-b - std::sqrt(disc)) * d;
            const glm::dvec3 rad = 3.0 * gltfBrdf(p, N, L, -d).total() * std::max(glm::dot(N, L), 0.0);
            const glm::vec3 want = srgbEncode(glm::vec3(rad));
            const glm::vec3 got = rr.image.at(x, y);
            for (int c = 0; c < 3; ++c)
              worst = std::max(worst, std::abs(static_cast<double>(got[c] - want[c])));
            ++compared;
          }
        EXPECT_GT(compared, 1000);
        EXPECT_LT(worst, 2e-3)  // measured 1.1e-3: the 192 × 384 mesh against the analytic sphere
            << "roughness " << roughness << " metallic " << metallic << " exact " << exact;
        std::printf(
            "roughness %.1f metallic %.0f %s: %d pixels, worst |tracer - closed form| = %.2e (display "
            "units)\n",
            static_cast<double>(roughness), static_cast<double>(metallic), exact ? "exact" : "fast", compared,
            worst);
      }
    }
  fs::remove_all(dir);
}

double meanAbsDiff(const ImageF& a, const ImageF& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.rgb.size(); ++i) s += std::abs(static_cast<double>(a.rgb[i] - b.rgb[i]));
  return s / static_cast<double>(a.rgb.size());
}

TEST(GltfReadScene, BrdfChoosesTheLaw) {
  // Our conversion of the Phong fixture carries extras.phong and PBR: the default (phong) renders
  // what the .3ds renders; gltf takes the PBR factors for every material.
  const fs::path dir = tempDir("law");
  const fs::path in = dir / "phong.3ds", out = dir / "phong.glb";
  fixtures::writeBytes(in, w3ds::write3ds(fixtures::phong()));
  ASSERT_EQ(convertFile(in, out, ConvertOptions{}).code, kExitOk);
  Diagnostics diag(out.string());
  Scene phong, gltf;
  ASSERT_TRUE(readGltfScene(out, GltfLaw::Phong, phong, diag));
  ASSERT_TRUE(readGltfScene(out, GltfLaw::Gltf, gltf, diag));
  ASSERT_FALSE(phong.materials.empty());
  for (const Material& m : phong.materials) EXPECT_FALSE(m.gltf.has_value());
  for (const Material& m : gltf.materials) EXPECT_TRUE(m.gltf.has_value());
  const ReadResult rr = read3dsFile(in);
  From3dsResult fr = sceneFrom3ds(rr.file, diag);
  for (Scene* s : {&phong, &gltf, &fr.scene}) {
    s->image.width = s->image.height = 96;
    s->image.spp = 4;
    fitDefaultView(*s);
  }
  RenderOptions opt;
  opt.threads = 1;
  RenderResult a, b, c;
  ASSERT_TRUE(render(phong, opt, a, diag));
  ASSERT_TRUE(render(gltf, opt, b, diag));
  ASSERT_TRUE(render(fr.scene, opt, c, diag));
  const double same = meanAbsDiff(a.image, c.image), other = meanAbsDiff(a.image, b.image);
  std::printf("phong law from .glb vs .3ds: mean |diff| %.2e; phong vs gltf law: %.2e\n", same, other);
  EXPECT_LT(same, 2e-3);  // the same law and view (Y-up instead of Z-up: rounding only)
  EXPECT_GT(other, 10.0 * same + 5e-3);
  fs::remove_all(dir);
}

TEST(GltfReadScene, WrittenGltfPbrIsWhatTheReaderReadsBack) {
  // writtenGltfPbr (what `phong3ds compare` shades) must be the material a viewer gets from our
  // file: write materials without maps, read them with the glTF law, compare field by field.
  Scene s;
  Material plain;
  plain.name = "plain";
  Material blinn = plain;
  blinn.name = "blinn";
  blinn.shader = Shader::Blinn;
  blinn.diffuse = {0.8f, 0.3f, 0.1f};
  blinn.specular = {0.2f, 0.9f, 0.4f};
  blinn.specular_level = 2.5f;  // clamped to specularFactor 1
  blinn.glossiness = 0.7f;
  Material glow = plain;
  glow.name = "glow";
  glow.self_illum = 0.4f;
  glow.opacity = 0.6f;  // BLEND
  Material coloured = plain;
  coloured.name = "coloured";
  coloured.self_illum_color = glm::vec3(0.1f, 0.5f, 0.9f);
  coloured.specular_level = 0.5f;
  for (const Material* m : {&plain, &blinn, &glow, &coloured}) s.materials.push_back(*m);
  TriMesh mesh = uvSphereMesh(glm::vec3(0.0f), 1.0f, 4, 6);
  mesh.name = "sphere";
  mesh.primitives.clear();
  const uint32_t per = static_cast<uint32_t>(mesh.indices.size() / 3 / 4) * 3;
  for (int k = 0; k < 4; ++k)
    mesh.primitives.push_back({k, per * static_cast<uint32_t>(k),
                               k == 3 ? static_cast<uint32_t>(mesh.indices.size()) - 3 * per : per});
  s.meshes.push_back(mesh);
  const fs::path dir = tempDir("written_pbr");
  for (const PbrMode mode : {PbrMode::Fitted, PbrMode::Formulas}) {
    SCOPED_TRACE(mode == PbrMode::Fitted ? "--pbr fitted" : "--pbr formulas");
    Diagnostics diag("written.gltf");
    GltfOptions options;
    options.pbr = mode;
    const GltfWriteResult wr = writeGltf(s, {}, dir / "written.gltf", options, diag);
    ASSERT_TRUE(wr.ok) << wr.error;
    Scene back;
    ASSERT_TRUE(readGltfScene(dir / "written.gltf", GltfLaw::Gltf, back, diag));
    ASSERT_EQ(back.materials.size(), s.materials.size());
    for (size_t i = 0; i < s.materials.size(); ++i) {
      SCOPED_TRACE(s.materials[i].name);
      ASSERT_TRUE(back.materials[i].gltf.has_value());
      const GltfPbr& r = *back.materials[i].gltf;
      const GltfPbr w = writtenGltfPbr(s.materials[i], mode);
      EXPECT_EQ(r.base_color, w.base_color);
      EXPECT_EQ(r.alpha, w.alpha);
      EXPECT_EQ(r.blend, w.blend);
      EXPECT_EQ(r.metallic, w.metallic);
      EXPECT_EQ(r.roughness, w.roughness);
      EXPECT_EQ(r.ior, w.ior);
      EXPECT_EQ(r.specular, w.specular);
      EXPECT_EQ(r.specular_color, w.specular_color);
      EXPECT_EQ(r.emissive, w.emissive);
      // writtenGltfMaterial (what compare and figure 8 render): those factors, the reader's opacity
      // and sidedness.
      const Material g = writtenGltfMaterial(s.materials[i], mode);
      ASSERT_TRUE(g.gltf.has_value());
      EXPECT_EQ(g.gltf->roughness, w.roughness);
      EXPECT_EQ(g.gltf->base_color, w.base_color);
      EXPECT_EQ(g.opacity, back.materials[i].opacity);
      EXPECT_EQ(g.two_sided, back.materials[i].two_sided);
    }
  }
  EXPECT_EQ(writtenGltfMaterial(glow).opacity, 0.6f);
  EXPECT_EQ(writtenGltfMaterial(plain).opacity, 1.0f);
  EXPECT_TRUE(writtenGltfPbr(glow).blend);
  EXPECT_EQ(writtenGltfPbr(blinn, PbrMode::Formulas).specular, 1.0f);
  // The formulas' closed form (docs/GLTF.md §2): Blinn n = 4·2^(10 g), roughness of the Walter
  // equivalence with n_B = n; specularColorFactor = linear(specular).
  const GltfPbr f = writtenGltfPbr(blinn, PbrMode::Formulas);
  EXPECT_NEAR(f.roughness, roughnessFromBlinnExponent(4.0 * std::pow(2.0, 7.0)), 1e-6);
  EXPECT_NEAR(f.specular_color.y, srgbToLinear(0.9), 1e-6);
  EXPECT_NEAR(f.base_color.x, srgbToLinear(0.8), 1e-6);
  fs::remove_all(dir);
}

TEST(GltfReadScene, AssimpWrittenFileRenders) {
  if (std::system("command -v assimp >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "assimp (assimp-utils) not installed";
  const fs::path dir = tempDir("assimp");
  const fs::path in = dir / "cube.3ds", out = dir / "cube.gltf";
  fixtures::writeBytes(in, w3ds::write3ds(fixtures::cube(1)));
  const std::string cmd =
      "assimp export '" + in.string() + "' '" + out.string() + "' -f gltf2 >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  Scene s;
  Diagnostics diag(out.string());
  ASSERT_TRUE(readGltfScene(out, GltfLaw::Phong, s, diag));
  size_t tris = 0;
  for (const TriMesh& m : s.meshes) tris += m.indices.size() / 3;
  EXPECT_EQ(tris, 12u);                                                   // the cube's 12 faces
  for (const Material& m : s.materials) EXPECT_TRUE(m.gltf.has_value());  // Assimp writes no extras.phong
  s.image.width = s.image.height = 64;
  s.image.spp = 1;
  fitDefaultView(s);
  RenderOptions opt;
  opt.threads = 1;
  opt.terms = true;
  RenderResult r;
  ASSERT_TRUE(render(s, opt, r, diag));
  double covered = 0.0, lit = 0.0;
  for (size_t i = 0; i < r.coverage.size(); ++i) {
    covered += static_cast<double>(r.coverage[i]);
    lit += r.coverage[i] > 0.0f && r.diffuse.rgb[3 * i] > 0.01f ? 1.0 : 0.0;
  }
  EXPECT_GT(covered, 64.0 * 64 * 0.1);  // the fitted view shows the cube
  EXPECT_GT(lit, 64.0 * 64 * 0.05);     // and the key light lights it
  fs::remove_all(dir);
}

// A quad facing the camera, textured with the 2×2 checker (white top-left), Lambert only
// (specularFactor 0, metallic 0), lit head-on by a directional light of intensity π (colour 1 in the
// tracer's unit): each pixel shows encode(factor × lin(texel)). KHR_texture_transform offset
// (0.5, 0) with REPEAT moves the checker by one texel.
void writeQuadGltf(const fs::path& file, const std::string& uri, bool offset) {
  const float P[] = {-1, 1, 0, -1, -1, 0, 1, -1, 0, 1, 1, 0};
  const float N[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const float T[] = {0, 0, 0, 1, 1, 1, 1, 0};
  const uint16_t I[] = {0, 1, 2, 0, 2, 3};
  std::vector<char> bin;
  auto put = [&](const void* p, size_t n) {
    bin.insert(bin.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
  };
  put(P, sizeof P);
  put(N, sizeof N);
  put(T, sizeof T);
  put(I, sizeof I);
  std::ofstream(file.parent_path() / "quad.bin", std::ios::binary)
      .write(bin.data(), static_cast<std::streamsize>(bin.size()));
  const std::string tt = offset ? R"(,"extensions":{"KHR_texture_transform":{"offset":[0.5,0]}})" : "";
  std::ofstream(file)
      << R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_specular","KHR_lights_punctual","KHR_texture_transform"],
"extensions":{"KHR_lights_punctual":{"lights":[{"type":"directional","intensity":3.14159265358979}]}},
"scenes":[{"nodes":[0,1,2]}],"nodes":[{"mesh":0},{"camera":0,"translation":[0,0,3]},{"extensions":{"KHR_lights_punctual":{"light":0}}}],
"cameras":[{"type":"perspective","perspective":{"yfov":0.76101275,"znear":0.1}}],
"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.8,0.5,0.2,1],"metallicFactor":0,"baseColorTexture":{"index":0)" +
             tt + R"(}},
"extensions":{"KHR_materials_specular":{"specularFactor":0}}}],
"textures":[{"source":0,"sampler":0}],"samplers":[{"magFilter":9729,"wrapS":10497,"wrapT":10497}],"images":[{"uri":")" +
             uri + R"("}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3,"material":0}]}],
"buffers":[{"uri":"quad.bin","byteLength":140}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":48},
{"buffer":0,"byteOffset":96,"byteLength":32},{"buffer":0,"byteOffset":128,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
{"bufferView":1,"componentType":5126,"count":4,"type":"VEC3"},{"bufferView":2,"componentType":5126,"count":4,"type":"VEC2"},
{"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"}]})";
}

TEST(GltfReadScene, BaseColorTextureWithTransform) {
  const fs::path dir = tempDir("texture");
  fixtures::writeBytes(dir / "checker board.png", fixtures::checkerPng());
  for (bool offset : {false, true}) {
    const fs::path f = dir / "quad.gltf";
    writeQuadGltf(f, "checker%20board.png", offset);
    Scene scene;
    Diagnostics diag(f.string());
    ASSERT_TRUE(readGltfScene(f, GltfLaw::Phong, scene, diag));
    ASSERT_TRUE(scene.materials.at(0).map(MapChannel::Diffuse).has_value());
    EXPECT_EQ(scene.materials[0].map(MapChannel::Diffuse)->file, "checker board.png");
    scene.image.width = scene.image.height = 64;
    scene.image.spp = 1;
    scene.shadows = false;
    RenderOptions opt;
    opt.threads = 1;
    RenderResult rr;
    ASSERT_TRUE(render(scene, opt, rr, diag));
    EXPECT_EQ(rr.stats.textures_loaded, 1u);
    // Quadrant centres: pixel 18 / 45 is world ±0.5 (1.2 · (2 · 18.5/64 − 1) = −0.506).
    const glm::vec3 white = srgbEncode(glm::vec3(0.8f, 0.5f, 0.2f));
    const struct {
      int x, y;
      bool white;
    } at[] = {{18, 18, true}, {45, 18, false}, {18, 45, false}, {45, 45, true}};
    for (const auto& q : at) {
      const glm::vec3 want = (q.white != offset) ? white : glm::vec3(0.0f);
      const glm::vec3 got = rr.image.at(q.x, q.y);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(got[c], want[c], 0.02f) << "pixel " << q.x << "," << q.y << " offset " << offset;
    }
  }
  fs::remove_all(dir);
}

TEST(GltfReadScene, BadFilesAreOneLineErrors) {
  const fs::path dir = tempDir("bad");
  const std::pair<const char*, const char*> cases[] = {
      {"syntax.gltf", R"({"asset":)"},
      {"index.gltf",
       R"({"asset":{"version":"2.0"},"buffers":[{"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAEAAAAHAAAA","byteLength":48}],
"bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":12}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
{"bufferView":1,"componentType":5125,"count":3,"type":"SCALAR"}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})"},
      {"past.gltf",
       R"({"asset":{"version":"2.0"},"buffers":[{"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAA","byteLength":12}],
"bufferViews":[{"buffer":0,"byteLength":12}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})"},
      {"cycle.gltf",
       R"({"asset":{"version":"2.0"},"nodes":[{"children":[1]},{"children":[0]}],"scenes":[{"nodes":[0]}]})"},
      {"huge.gltf",
       R"({"asset":{"version":"2.0"},"accessors":[{"componentType":5126,"count":1000000000,"type":"VEC3"}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})"}};
  for (const auto& [name, text] : cases) {
    const fs::path f = dir / name;
    std::ofstream(f) << text;
    Scene s;
    Diagnostics diag(f.string());
    EXPECT_FALSE(readGltfScene(f, GltfLaw::Phong, s, diag)) << name;
    ASSERT_TRUE(diag.hasErrors()) << name;
    const std::string line = diag.items().front().str();
    const std::string why = std::string(name) == "syntax.gltf"  ? "parse error"
                            : std::string(name) == "index.gltf" ? "index 7 past its 3 vertices"
                            : std::string(name) == "past.gltf"  ? "elements extend past bufferView 0"
                            : std::string(name) == "cycle.gltf" ? "more than one parent"
                                                                : "without a bufferView";
    EXPECT_NE(line.find(why), std::string::npos) << line;
    EXPECT_NE(line.find(f.string()), std::string::npos) << line;
    EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace p3ds
