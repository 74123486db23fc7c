// make_scale_inputs: the inputs of tests/bench/bench_scale.sh, written by the project's own chunk
// writer (writer3ds; the large file and the materials by bench/big_file.h).
//
//   make_scale_inputs big OUT.3ds [MESHES]   one large file: MESHES (default 49) meshes of 60,000
//                                            points and 65,000 faces with UVs, smoothing groups,
//                                            a material group and a matrix, then 200 textured
//                                            materials last (after every mesh, so a
//                                            materials-only reader must walk past ~100 MB)
//   make_scale_inputs tree DIR [FILES]       FILES (default 10,000) small files in 100 folders
//                                            (DIR/dNN/fNNNNN.3ds): a sphere of 91 to 273 points
//                                            and one or two materials each, the sizes and
//                                            colours varying with the file's number
//
// The content is a function of the arguments only, so two runs write byte-identical files.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "bench/big_file.h"
#include "writer3ds/writer3ds.h"

namespace fs = std::filesystem;
using namespace p3ds;

namespace {

// A UV sphere of `rings` × `segs` quads split into triangles; faces of the upper half use the
// first material, of the lower half the second (when there are two).
raw::Object sphere(int rings, int segs, double radius, int materials) {
  raw::Object o;
  raw::Mesh m;
  constexpr double pi = std::numbers::pi;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segs; ++s) {
      const double th = pi * r / rings, ph = 2 * pi * s / segs;
      m.points.emplace_back(static_cast<float>(radius * std::sin(th) * std::cos(ph)),
                            static_cast<float>(radius * std::sin(th) * std::sin(ph)),
                            static_cast<float>(radius * std::cos(th)));
      m.uvs.emplace_back(static_cast<float>(s) / static_cast<float>(segs),
                         static_cast<float>(r) / static_cast<float>(rings));
    }
  raw::MaterialGroup g0, g1;
  g0.material = "material_0";
  g1.material = "material_1";
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segs; ++s) {
      const auto a = static_cast<uint16_t>(r * (segs + 1) + s), b = static_cast<uint16_t>(a + segs + 1);
      for (const raw::Face& f :
           {raw::Face{a, b, static_cast<uint16_t>(a + 1), 7},
            raw::Face{static_cast<uint16_t>(a + 1), b, static_cast<uint16_t>(b + 1), 7}}) {
        (materials > 1 && 2 * r >= rings ? g1 : g0).faces.push_back(static_cast<uint16_t>(m.faces.size()));
        m.faces.push_back(f);
      }
    }
  m.smoothing.assign(m.faces.size(), 1u);
  m.groups.push_back(std::move(g0));
  if (materials > 1) m.groups.push_back(std::move(g1));
  o.mesh = std::move(m);
  return o;
}

bool writeFile(const fs::path& p, const std::vector<uint8_t>& bytes) {
  FILE* f = std::fopen(p.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  return std::fclose(f) == 0 && ok;
}

int big(const fs::path& out, int meshes) {
  if (!writeFile(out, bench::makeBigFile(meshes, 200, bench::MaterialsAt::End))) {
    std::fprintf(stderr, "make_scale_inputs: %s: cannot write\n", out.c_str());
    return 4;
  }
  return 0;
}

int tree(const fs::path& dir, int files) {
  for (int i = 0; i < files; ++i) {
    char folder[16], name[32];
    std::snprintf(folder, sizeof folder, "d%02d", i % 100);
    std::snprintf(name, sizeof name, "f%05d.3ds", i);
    const fs::path d = dir / folder;
    std::error_code ec;
    fs::create_directories(d, ec);
    raw::File f;
    f.root_id = 0x4D4D;
    f.m3d_version = 3;
    f.mesh_version = 3;
    f.master_scale = 1.0f;
    const int nmat = 1 + i % 2;
    for (int k = 0; k < nmat; ++k) f.materials.push_back(bench::generatedMaterial(i + k, false));
    raw::Object o = sphere(6 + i % 7, 12 + i % 9, 1.0 + (i % 10) * 0.1, nmat);
    o.name = "obj" + std::to_string(i);
    f.objects.push_back(std::move(o));
    if (!writeFile(d / name, w3ds::write3ds(f))) {
      std::fprintf(stderr, "make_scale_inputs: %s: cannot write\n", (d / name).c_str());
      return 4;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (argc < 3 || argc > 4 || (mode != "big" && mode != "tree")) {
    std::fprintf(stderr, "usage: make_scale_inputs big OUT.3ds [MESHES] | tree DIR [FILES]\n");
    return 1;
  }
  const int n = argc == 4 ? std::atoi(argv[3]) : (mode == "big" ? 49 : 10000);
  if (n <= 0) {
    std::fprintf(stderr, "make_scale_inputs: the count must be positive\n");
    return 1;
  }
  return mode == "big" ? big(argv[2], n) : tree(argv[2], n);
}
