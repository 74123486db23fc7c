// p3ds_make_samples OUTDIR — writes the bundled sample files (samples/README.md says what each
// holds) with writer3ds. Every value here is a literal of the sample's design, chosen to
// exercise the Phong fields of docs/FORMAT_3DS.md §4 and the scene of docs/MODEL.md §14 (a green Phong
// sphere and a box, one key light, scene ambient 0.15 grey, a camera).
// Coordinates are 3DS's: Z up, V up in TEX_VERTS.
#include <png.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/diag.h"
#include "writer3ds/writer3ds.h"

namespace {

using namespace p3ds;

raw::ColorChunk c24(uint8_t r, uint8_t g, uint8_t b) {
  raw::ColorChunk c;
  c.color_24 = raw::Rgb8{r, g, b};
  return c;
}
raw::Percent ipct(int16_t v) { return raw::Percent{raw::Percent::Kind::Int, v, 0.0f}; }
raw::Percent fpct(float v) { return raw::Percent{raw::Percent::Kind::Float, 0, v}; }

// What 3ds Max writes in every material (docs/FORMAT_3DS.md §6), around the given colours.
raw::Material maxMaterial(const std::string& name, raw::ColorChunk diffuse, int16_t level, int16_t gloss) {
  raw::Material m;
  m.name = name;
  m.ambient = diffuse;  // 3ds Max locks ambient to diffuse by default
  m.diffuse = diffuse;
  m.specular = c24(229, 229, 229);
  m.shininess = ipct(gloss);
  m.shin2pct = ipct(level);
  m.transparency = ipct(0);
  m.xpfall = ipct(0);
  m.refblur = ipct(0);
  m.self_ilpct = ipct(0);
  m.xpfallin = true;
  m.wire_size = 1.0f;
  m.shading = 3;
  return m;
}

std::vector<raw::Material> sceneMaterials() {
  std::vector<raw::Material> v;
  // The paper's base material (docs/MODEL.md §14): diffuse (0.10, 0.55, 0.10) = (26, 140, 26), level 100 %,
  // glossiness 30, soften (the PHONGSOFT flag).
  raw::Material green = maxMaterial("GREEN PHONG", c24(26, 140, 26), 100, 30);
  green.phongsoft = true;
  v.push_back(green);
  // A diffuse map with a UV transform: tiling 2 × 2, U offset 0.25, rotated 30°, blur 7 %.
  raw::Material checker = maxMaterial("CHECKER", c24(200, 200, 200), 50, 25);
  raw::MapBlock t;
  t.amount = ipct(100);
  t.file = "CHECKER.PNG";
  t.tiling = 0;
  t.blur = 0.07f;
  t.u_scale = 2.0f;
  t.v_scale = 2.0f;
  t.u_offset = 0.25f;
  t.v_offset = 0.0f;
  t.rotation_deg = 30.0f;
  checker.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = t;
  v.push_back(checker);
  // Transparent, two-sided, overloaded highlight; colours written as COLOR_24 + LIN_COLOR_24
  // (the linear one wins), transparency as a FLOAT_PERCENTAGE fraction.
  raw::Material glass = maxMaterial("GLASS", c24(120, 160, 230), 200, 60);
  glass.diffuse->lin_color_24 = raw::Rgb8{100, 150, 225};
  glass.transparency = fpct(0.5f);
  glass.two_side = true;
  v.push_back(glass);
  // Self-illuminated (80 %, and the old flag).
  raw::Material lamp = maxMaterial("LAMP", c24(255, 220, 120), 0, 10);
  lamp.self_ilpct = ipct(80);
  lamp.self_illum = true;
  v.push_back(lamp);
  // Metal shading, glossiness as a float fraction 0.75, level 150 %.
  raw::Material metal = maxMaterial("METAL", c24(180, 120, 60), 150, 0);
  metal.shininess = fpct(0.75f);
  metal.shading = 4;
  v.push_back(metal);
  return v;
}

struct MeshBuilder {
  raw::Mesh m;
  uint16_t add(glm::vec3 p, glm::vec2 uv) {
    m.points.push_back(p);
    m.uvs.push_back(uv);
    return static_cast<uint16_t>(m.points.size() - 1);
  }
  void tri(uint16_t a, uint16_t b, uint16_t c, uint32_t smooth) {
    m.faces.push_back(raw::Face{a, b, c, 0x7});
    m.smoothing.push_back(smooth);
  }
};

// UV sphere: `seg` segments around Z, `rings` rings pole to pole, one smoothing group (bit 0).
raw::Mesh sphere(glm::vec3 c, float r, int seg, int rings) {
  MeshBuilder b;
  for (int i = 0; i <= rings; ++i) {
    const double lat = -std::numbers::pi / 2 + std::numbers::pi * i / rings;
    for (int j = 0; j <= seg; ++j) {
      const double lon = 2 * std::numbers::pi * j / seg;
      const glm::vec3 p(static_cast<float>(std::cos(lat) * std::cos(lon)),
                        static_cast<float>(std::cos(lat) * std::sin(lon)), static_cast<float>(std::sin(lat)));
      b.add(c + r * p, glm::vec2(static_cast<float>(j) / static_cast<float>(seg),
                                 static_cast<float>(i) / static_cast<float>(rings)));
    }
  }
  auto at = [&](int i, int j) { return static_cast<uint16_t>(i * (seg + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      // Counter-clockwise seen from outside; the pole triangles that would be degenerate are left out.
      if (i != 0) b.tri(at(i, j), at(i, j + 1), at(i + 1, j + 1), 1);
      if (i + 1 != rings) b.tri(at(i, j), at(i + 1, j + 1), at(i + 1, j), 1);
    }
  b.m.matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, c.x, c.y, c.z};
  return b.m;
}

// Axis-aligned box, 4 points per side (own UVs), each side its own smoothing group (faceted).
raw::Mesh box(glm::vec3 c, glm::vec3 size) {
  MeshBuilder b;
  const glm::vec3 h = size * 0.5f;
  // For each side: normal axis n, and two in-plane axes u, v with u × v = n.
  const glm::vec3 axes[6][3] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}},
                                {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {1, 0, 0}, {0, -1, 0}}};
  for (int s = 0; s < 6; ++s) {
    const glm::vec3 n = axes[s][0], u = axes[s][1], v = axes[s][2];
    const uint16_t p0 = b.add(c + h * (n - u - v), {0, 0});
    const uint16_t p1 = b.add(c + h * (n + u - v), {1, 0});
    const uint16_t p2 = b.add(c + h * (n + u + v), {1, 1});
    const uint16_t p3 = b.add(c + h * (n - u + v), {0, 1});
    b.tri(p0, p1, p2, 1u << s);
    b.tri(p0, p2, p3, 1u << s);
  }
  b.m.matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, c.x, c.y, c.z};
  return b.m;
}

raw::Object meshObject(const std::string& name, raw::Mesh m, std::vector<raw::MaterialGroup> groups) {
  m.groups = std::move(groups);
  raw::Object o;
  o.name = name;
  o.mesh = std::move(m);
  return o;
}

std::vector<uint16_t> allFaces(const raw::Mesh& m) {
  std::vector<uint16_t> v(m.faces.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<uint16_t>(i);
  return v;
}

raw::File phongScene() {
  raw::File f;
  f.root_id = 0x4D4D;
  f.m3d_version = 3;
  f.mesh_version = 3;
  f.master_scale = 1.0f;
  f.ambient_light = raw::ColorChunk{};
  f.ambient_light->color_f = raw::RgbF{0.15f, 0.15f, 0.15f};
  f.materials = sceneMaterials();

  raw::Mesh s = sphere({0, 0, 0}, 1.0f, 32, 16);
  std::vector<uint16_t> sf = allFaces(s);
  f.objects.push_back(meshObject("Sphere01", s, {{"GREEN PHONG", sf}}));

  // The box's sides alternate between two materials, so its groups are not contiguous:
  // sides +X, +Y, +Z (faces 0,1, 4,5, 8,9) CHECKER, the others METAL — listed in reverse order.
  raw::Mesh bx = box({2.5f, 0, 0}, {1.6f, 1.6f, 1.6f});
  f.objects.push_back(
      meshObject("Box01", bx, {{"CHECKER", {9, 8, 5, 4, 1, 0}}, {"METAL", {2, 3, 6, 7, 10, 11}}}));

  raw::Mesh bulb = sphere({-2.0f, 1.5f, 1.5f}, 0.3f, 12, 6);
  std::vector<uint16_t> bf = allFaces(bulb);
  f.objects.push_back(meshObject("Bulb01", bulb, {{"LAMP", bf}}));

  MeshBuilder g;
  const uint16_t a = g.add({-4, -4, -1}, {0, 0}), b = g.add({4, -4, -1}, {1, 0}),
                 c = g.add({4, 4, -1}, {1, 1}), d = g.add({-4, 4, -1}, {0, 1});
  g.tri(a, b, c, 1);
  g.tri(a, c, d, 1);
  g.m.matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1};
  f.objects.push_back(meshObject("Ground01", g.m, {{"GLASS", {0, 1}}}));

  raw::Object light;
  light.name = "Key01";
  light.light = raw::Light{};
  light.light->position = glm::vec3(-3.0f, -3.0f, 3.0f);  // upper-left-front of the sphere, camera side
  light.light->color = raw::ColorChunk{};
  light.light->color->color_f = raw::RgbF{1.0f, 1.0f, 1.0f};
  light.light->multiplier = 1.0f;
  f.objects.push_back(light);

  raw::Object spot;
  spot.name = "Spot01";
  spot.light = raw::Light{};
  spot.light->position = glm::vec3(3.0f, -4.0f, 5.0f);
  spot.light->color = raw::ColorChunk{};
  spot.light->color->color_f = raw::RgbF{0.5f, 0.5f, 0.5f};
  spot.light->spot = raw::Light::Spot{glm::vec3(2.5f, 0.0f, 0.0f), 20.0f, 35.0f};
  spot.light->off = true;  // present but switched off
  f.objects.push_back(spot);

  raw::Object cam;
  cam.name = "Camera01";
  cam.camera = raw::Camera{};
  cam.camera->position = glm::vec3(1.25f, -7.0f, 1.5f);
  cam.camera->target = glm::vec3(1.25f, 0.0f, 0.0f);
  cam.camera->roll_deg = 0.0f;
  cam.camera->lens_mm = 50.0f;
  cam.camera->near_range = 0.1f;
  cam.camera->far_range = 100.0f;
  f.objects.push_back(cam);

  f.keyframer = raw::KeyframerHeader{5, "PHONG3DS", 100};
  return f;
}

// The scene's materials and the paper's parameter sweeps (docs/MODEL.md §14, figures 5 and 6).
raw::File materialLibrary() {
  raw::File f;
  f.root_id = 0x3DAA;
  f.materials = sceneMaterials();
  for (int16_t level : {int16_t{0}, int16_t{25}, int16_t{50}, int16_t{100}, int16_t{200}, int16_t{500}}) {
    raw::Material m = maxMaterial("LEVEL " + std::to_string(level), c24(26, 140, 26), level, 30);
    m.phongsoft = true;
    f.materials.push_back(m);
  }
  for (int16_t gloss : {int16_t{0}, int16_t{10}, int16_t{25}, int16_t{50}, int16_t{75}, int16_t{100}})
    f.materials.push_back(maxMaterial("GLOSS " + std::to_string(gloss), c24(26, 140, 26), 100, gloss));
  return f;
}

// A 3D Studio (DOS)-style file: float colours, old tiling/blur chunks, DECAL flag, a bump map
// with MAT_BUMP_PERCENT and an opacity mask, no keyframer.
raw::File oldFormat() {
  raw::File f;
  f.root_id = 0x4D4D;
  f.m3d_version = 2;
  f.mesh_version = 2;
  raw::Material m;
  m.name = "OLDSTONE";
  m.ambient = raw::ColorChunk{};
  m.ambient->color_f = raw::RgbF{0.1f, 0.1f, 0.1f};
  m.diffuse = raw::ColorChunk{};
  m.diffuse->color_f = raw::RgbF{0.6f, 0.55f, 0.5f};
  m.specular = raw::ColorChunk{};
  m.specular->color_f = raw::RgbF{1.0f, 1.0f, 1.0f};
  m.shininess = ipct(40);
  m.shin2pct = ipct(60);
  m.shading = 2;
  m.decal = true;
  raw::MapBlock tex;
  tex.amount = ipct(75);
  tex.file = "STONE.GIF";
  tex.tiling_old = 0x1;
  tex.blur_old = 1.0f;
  m.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = tex;
  raw::MapBlock bump;
  bump.amount = ipct(20);
  bump.file = "STONEBMP.GIF";
  bump.bump_percent = 80;
  m.maps[static_cast<size_t>(raw::MapSlot::Bump)] = bump;
  raw::MapBlock mask;
  mask.file = "STONEMSK.GIF";
  m.masks[static_cast<size_t>(raw::MapSlot::Opacity)] = mask;
  f.materials.push_back(m);
  raw::Mesh b = box({0, 0, 0}, {2, 2, 2});
  std::vector<uint16_t> all = allFaces(b);
  f.objects.push_back(meshObject("STONE", b, {{"OLDSTONE", all}}));
  return f;
}

// A 64 × 64 RGB checker of 8 × 8 squares (light grey / dark grey), written with libpng.
std::vector<uint8_t> checkerPng() {
  std::vector<uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return {};
  }
  png_set_write_fn(
      png, &out,
      [](png_structp p, png_bytep data, png_size_t n) {
        auto* v = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(p));
        v->insert(v->end(), data, data + n);
      },
      nullptr);
  constexpr int N = 64;
  png_set_IHDR(png, info, N, N, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<uint8_t> row(N * 3);
  for (int y = 0; y < N; ++y) {
    for (int x = 0; x < N; ++x) {
      const uint8_t v = ((x / 8) + (y / 8)) % 2 ? 230 : 40;
      row[static_cast<size_t>(x * 3)] = row[static_cast<size_t>(x * 3 + 1)] =
          row[static_cast<size_t>(x * 3 + 2)] = v;
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::fprintf(argc == 2 ? stdout : stderr,
                 "usage: p3ds_make_samples OUTDIR   (writes the bundled sample files)\n");
    return argc == 2 ? p3ds::kExitOk : p3ds::kExitUsage;
  }
  const std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "p3ds_make_samples: cannot create %s: %s\n", dir.string().c_str(),
                 ec.message().c_str());
    return p3ds::kExitWriteFailed;
  }
  const std::vector<uint8_t> png = checkerPng();
  if (png.empty()) {
    std::fprintf(stderr, "p3ds_make_samples: libpng failed to encode CHECKER.PNG\n");
    return p3ds::kExitWriteFailed;
  }
  const std::pair<const char*, std::vector<uint8_t>> files[] = {
      {"phong_scene.3ds", p3ds::w3ds::write3ds(phongScene())},
      {"materials.mli", p3ds::w3ds::write3ds(materialLibrary())},
      {"old_format.3ds", p3ds::w3ds::write3ds(oldFormat())},
      {"CHECKER.PNG", png},
  };
  for (const auto& [name, bytes] : files) {
    const std::string err = p3ds::writeFileAtomic(dir / name, bytes);
    if (!err.empty()) {
      std::fprintf(stderr, "p3ds_make_samples: %s: %s\n", (dir / name).string().c_str(), err.c_str());
      return p3ds::kExitWriteFailed;
    }
  }
  return p3ds::kExitOk;
}
