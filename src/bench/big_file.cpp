#include "bench/big_file.h"

#include <cmath>
#include <numeric>
#include <string>

#include "writer3ds/writer3ds.h"

namespace p3ds::bench {

raw::Material generatedMaterial(int i, bool textured) {
  raw::Material m;
  m.name = "material_" + std::to_string(i);
  raw::ColorChunk c;
  c.color_24 = raw::Rgb8{static_cast<uint8_t>(i * 37), static_cast<uint8_t>(140 + i % 50), 25};
  m.ambient = c;
  m.diffuse = c;
  raw::ColorChunk sc;
  sc.color_24 = raw::Rgb8{229, 229, 229};
  m.specular = sc;
  raw::Percent p;
  p.int_value = static_cast<int16_t>(i % 100);
  m.shininess = p;
  m.shin2pct = p;
  m.shading = 3;
  if (textured) {
    raw::MapBlock map;
    map.chunk_id = 0xA200;
    map.file = "TEX" + std::to_string(i % 100) + ".PNG";
    raw::Percent amount;
    amount.int_value = 100;
    map.amount = amount;
    m.maps[static_cast<size_t>(raw::MapSlot::Texture1)] = map;
  }
  return m;
}

raw::Object bigMesh() {
  raw::Object o;
  raw::Mesh m;
  const int nv = 60000, nf = 65000;
  m.points.resize(nv);
  m.uvs.resize(nv);
  for (int i = 0; i < nv; ++i) {
    const float a = static_cast<float>(i) * 0.001f;
    m.points[static_cast<size_t>(i)] = glm::vec3(std::cos(a), std::sin(a), static_cast<float>(i) * 1e-4f);
    m.uvs[static_cast<size_t>(i)] = glm::vec2(a, 1.0f - a);
  }
  m.faces.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const auto a = static_cast<uint16_t>(f % (nv - 2));
    m.faces[static_cast<size_t>(f)] =
        raw::Face{a, static_cast<uint16_t>(a + 1), static_cast<uint16_t>(a + 2), 7};
  }
  m.smoothing.assign(nf, 1u);
  raw::MaterialGroup g;
  g.material = "material_0";
  g.faces.resize(nf);
  std::iota(g.faces.begin(), g.faces.end(), uint16_t{0});
  m.groups.push_back(std::move(g));
  m.matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  o.mesh = std::move(m);
  return o;
}

std::vector<uint8_t> makeBigFile(int meshes, int materials, MaterialsAt where) {
  w3ds::ChunkWriter w;
  w.open(0x4D4D);
  w.u32Chunk(0x0002, 3);
  w.open(0x3D3D);
  w.u32Chunk(0x3D3E, 3);
  w.floatChunk(0x0100, 1.0f);
  auto writeMaterials = [&] {
    for (int i = 0; i < materials; ++i) w3ds::writeMaterial(w, generatedMaterial(i, true));
  };
  if (where == MaterialsAt::Start) writeMaterials();
  raw::Object o = bigMesh();
  for (int i = 0; i < meshes; ++i) {
    o.name = "mesh_" + std::to_string(i);
    w3ds::writeObject(w, o);
  }
  if (where == MaterialsAt::End) writeMaterials();
  w.close();
  w.close();
  return w.take();
}

}  // namespace p3ds::bench
