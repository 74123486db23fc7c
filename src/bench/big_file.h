#pragma once
// The generated .3ds inputs of the throughput measurements, written by the project's own chunk
// writer (writer3ds): the file `phong3ds bench` parses in memory and the ones
// tests/bench/make_scale_inputs writes for tests/bench/bench_scale.sh. Library
// p3ds::bench_inputs (writer3ds only), so that the input generator needs none of the benchmark.
// The content is a function of the arguments only: two calls give the same bytes.
#include <cstdint>
#include <vector>

#include "reader/raw3ds.h"

namespace p3ds::bench {

// Material i: "material_<i>", Phong, ambient = diffuse (i·37 mod 256, 140 + i mod 50, 25) in
// bytes, specular (229, 229, 229), shininess and its strength i mod 100 %; `textured`: a
// Texture 1 map "TEX<i mod 100>.PNG" at 100 %.
raw::Material generatedMaterial(int i, bool textured);

// One mesh of 60,000 points on a helix with UVs and 65,000 faces (a strip), smoothing group 1,
// every face in one group of "material_0", an identity matrix; unnamed.
raw::Object bigMesh();

// Where makeBigFile puts the materials: before the meshes, or after all of them (so that a
// materials-only reader must walk past every mesh chunk first).
enum class MaterialsAt { Start, End };

// M3DMAGIC with version 3, MDATA with mesh version 3 and master scale 1, `materials` textured
// generatedMaterial()s and `meshes` copies of bigMesh() named "mesh_<k>" (≈ 2.1 MB each).
std::vector<uint8_t> makeBigFile(int meshes, int materials, MaterialsAt where);

}  // namespace p3ds::bench
