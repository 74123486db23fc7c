// make_look_fixtures DIR: writes DIR/look_grid.mli, the constructed materials of the three.js
// agreement test (docs/GLTF.md §10), and the same materials as DIR/look_grid.3ds (a .3ds with
// one triangle per material, since Assimp refuses a file without faces: the corpus of bench
// look's end-to-end test): Phong materials over
// glossiness 0…100 % in steps of 10 at specular levels 30, 100 and 200 %, Soften on at three
// glossinesses, a tinted specular colour, a dark and a saturated diffuse, a black specular.
// Each name says what it is: g<glossiness %>_l<level %>[_soft|_tint|_dark|_red|_nospec].
#include <cstdio>
#include <string>

#include "fixtures.h"

namespace {

using p3ds::raw::Percent;

p3ds::raw::Material grid(int gloss, int level, p3ds::raw::Rgb8 diffuse = {150, 110, 80},
                         p3ds::raw::Rgb8 specular = {230, 230, 230}, const std::string& tag = "") {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on a chain of + over std::string.
  std::string name = "g";
  name += std::to_string(gloss);
  name += "_l";
  name += std::to_string(level);
  if (!tag.empty()) name += "_", name += tag;
  p3ds::raw::Material m = p3ds::fixtures::colorMaterial(name, diffuse);
  m.specular->color_24 = specular;
  m.shininess = Percent{Percent::Kind::Int, static_cast<int16_t>(gloss), 0};
  m.shin2pct = Percent{Percent::Kind::Int, static_cast<int16_t>(level), 0};
  m.shading = 3;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_look_fixtures DIR\n");
    return 1;
  }
  p3ds::raw::File f;
  f.root_id = 0x3DAA;  // a material library: materials, no geometry
  for (int level : {30, 100, 200})
    for (int gloss = 0; gloss <= 100; gloss += 10) f.materials.push_back(grid(gloss, level));
  for (int gloss : {20, 50, 80}) {
    p3ds::raw::Material m = grid(gloss, 100, {150, 110, 80}, {230, 230, 230}, "soft");
    m.phongsoft = true;
    f.materials.push_back(m);
  }
  f.materials.push_back(grid(60, 100, {150, 110, 80}, {255, 190, 90}, "tint"));
  f.materials.push_back(grid(40, 100, {30, 30, 40}, {230, 230, 230}, "dark"));
  f.materials.push_back(grid(40, 100, {220, 20, 20}, {230, 230, 230}, "red"));
  f.materials.push_back(grid(40, 100, {150, 110, 80}, {0, 0, 0}, "nospec"));
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  p3ds::fixtures::writeBytes(dir / "look_grid.mli", p3ds::w3ds::write3ds(f));
  f.root_id = 0x4D4D;
  f.m3d_version = 3;
  f.mesh_version = 3;
  f.master_scale = 1.0f;
  for (size_t i = 0; i < f.materials.size(); ++i) {
    p3ds::raw::Mesh m;
    const float x = static_cast<float>(i);
    m.points = {{x, 0, 0}, {x + 1, 0, 0}, {x, 1, 0}};
    m.faces = {{0, 1, 2, 7}};
    m.groups = {{*f.materials[i].name, {0}}};
    f.objects.push_back(p3ds::fixtures::meshObject("tri" + std::to_string(i), m));
  }
  p3ds::fixtures::writeBytes(dir / "look_grid.3ds", p3ds::w3ds::write3ds(f));
  return 0;
}
