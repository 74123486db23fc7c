#pragma once
// An asset tree with textures in every layout and format the lookup and the conversion handle
// (docs/GLTF.md §2 "Textures"), written by the tests: the .3ds with writer3ds, the images through
// OpenImageIO (image.h writeStoredImage). One material per map, one quad per material.
//
//   game/models/ship.3ds
//   game/models/flag.gif              FLAG.GIF      GIF, 2 frames (the first is carried)
//   game/models/wood.png              (text, not an image: passed over)
//   game/models/sub/lights.bmp        LIGHTS.BMP    BMP 24-bit, diffuse and self-illumination
//   game/textures/medres/hull.tga     HULL.TGA      TGA 32-bit (alpha), the larger of two candidates
//   game/textures/lores/hull.tga                    TGA 32-bit, smaller
//   game/textures/crate-base.tga      crate-base.t  TGA 24-bit, name cut to 12 characters
//   game/textures/wood.png            WOOD.PNG      PNG, copied as it is
//   game/textures/evil.png  → ../../outside/evil.png (a link leading out: refused)
//   game/Maps/deck.tif                DECK.TIF      TIFF 16-bit RGBA
//   (nowhere)                         HORSE.JPG     missing
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "fixtures.h"
#include "image/image.h"
#include "support/pixel_pattern.h"

namespace p3ds::fixtures {

struct ShipTexture {
  std::string map;       // the name the .3ds stores
  std::string material;  // the material using it as its diffuse map
  std::string rel;       // the image carried, relative to the tree ("" if none)
  std::vector<StoredImage> frames;
};

inline std::vector<ShipTexture> shipTextures() {
  return {
      {"HULL.TGA", "hull", "game/textures/medres/hull.tga", {hashedPixels(16, 8, 4, 8, 0, 1)}},
      {"DECK.TIF", "deck", "game/Maps/deck.tif", {hashedPixels(5, 7, 4, 16, 0, 2)}},
      {"LIGHTS.BMP", "lights", "game/models/sub/lights.bmp", {hashedPixels(9, 4, 3, 8, 0, 3)}},
      {"FLAG.GIF",
       "flag",
       "game/models/flag.gif",
       {hashedPixels(6, 6, 3, 8, 4, 4), hashedPixels(6, 6, 3, 8, 4, 5)}},
      {"crate-base.t", "crate", "game/textures/crate-base.tga", {hashedPixels(7, 3, 3, 8, 0, 6)}},
      {"WOOD.PNG", "wood", "game/textures/wood.png", {hashedPixels(4, 4, 3, 8, 0, 7)}},
      {"HORSE.JPG", "horse", "", {}},
      {"EVIL.PNG", "evil", "", {}},
  };
}

inline raw::File shipFile() {
  raw::File f = baseFile();
  raw::Mesh mesh;
  uint16_t k = 0;
  for (const ShipTexture& t : shipTextures()) {
    raw::Material m = colorMaterial(t.material, {51, 102, 204});
    raw::MapBlock tex;
    tex.chunk_id = 0xA200;
    tex.amount = raw::Percent{raw::Percent::Kind::Int, 100, 0};
    tex.file = t.map;
    m.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = tex;
    if (t.material == "lights") {
      raw::MapBlock self = tex;
      self.chunk_id = 0xA33D;
      m.maps[static_cast<size_t>(raw::MapSlot::SelfIllum)] = self;
    }
    f.materials.push_back(m);
    const float x = static_cast<float>(k) * 1.5f;
    const auto b = static_cast<uint16_t>(4 * k);
    for (auto [px, py] : {std::pair{0.f, 0.f}, {1.f, 0.f}, {1.f, 1.f}, {0.f, 1.f}}) {
      mesh.points.push_back({x + px, py, 0});
      mesh.uvs.push_back({px, py});
    }
    mesh.faces.push_back({b, static_cast<uint16_t>(b + 1), static_cast<uint16_t>(b + 2), 7});
    mesh.faces.push_back({b, static_cast<uint16_t>(b + 2), static_cast<uint16_t>(b + 3), 7});
    mesh.groups.push_back({t.material, {static_cast<uint16_t>(2 * k), static_cast<uint16_t>(2 * k + 1)}});
    mesh.smoothing.push_back(1);
    mesh.smoothing.push_back(1);
    ++k;
  }
  f.objects.push_back(meshObject("ship", mesh));
  return f;
}

// Writes the tree under root; "" on success, else what failed.
inline std::string writeShipTree(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  fs::create_directories(root / "game/models");
  writeBytes(root / "game/models/ship.3ds", w3ds::write3ds(shipFile()));
  for (const ShipTexture& t : shipTextures()) {
    if (t.rel.empty()) continue;
    fs::create_directories((root / t.rel).parent_path());
    if (std::string e = writeStoredImage(root / t.rel, t.frames); !e.empty()) return t.rel + ": " + e;
  }
  fs::create_directories(root / "game/textures/lores");
  if (std::string e =
          writeStoredImage(root / "game/textures/lores/hull.tga", {hashedPixels(4, 2, 4, 8, 0, 9)});
      !e.empty())
    return e;
  std::ofstream(root / "game/models/wood.png") << "not an image, whatever its name says\n";
  fs::create_directories(root / "outside");
  if (std::string e = writeStoredImage(root / "outside/evil.png", {hashedPixels(2, 2, 3, 8, 0, 10)});
      !e.empty())
    return e;
  std::error_code ec;
  fs::create_symlink("../../outside/evil.png", root / "game/textures/evil.png", ec);
  return ec ? "symlink: " + ec.message() : std::string();
}

}  // namespace p3ds::fixtures
