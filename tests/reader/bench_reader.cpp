// bench_reader: full read vs materials-only read of a large generated .3ds (issue 2 item 4).
// The file (~103 MB) is generated in memory with writer3ds: 49 meshes of 60 000 points with
// UVs, 65 000 faces in two interleaved material groups and smoothing groups, plus 50 materials
// with a diffuse map each. Reports bytes/s (MB/s) for both reads.
//   bench_reader [--benchmark_repetitions=N ...]   (Google Benchmark flags)
#include <benchmark/benchmark.h>

#include <cstdio>

#include "reader/reader.h"
#include "writer3ds/writer3ds.h"

namespace {

using namespace p3ds;

const std::vector<uint8_t>& bigFile() {
  static const std::vector<uint8_t> bytes = [] {
    raw::File f;
    f.root_id = chunk::M3DMAGIC;
    f.m3d_version = 3;
    f.mesh_version = 3;
    f.master_scale = 1.0f;
    for (int i = 0; i < 50; ++i) {
      raw::Material m;
      m.name = "MATERIAL " + std::to_string(i);
      m.diffuse = raw::ColorChunk{};
      m.diffuse->color_24 = raw::Rgb8{static_cast<uint8_t>(i * 5), 128, 64};
      m.specular = m.diffuse;
      m.shininess = raw::Percent{raw::Percent::Kind::Int, static_cast<int16_t>(i), 0};
      m.shin2pct = raw::Percent{raw::Percent::Kind::Int, 100, 0};
      m.two_side = (i % 2) == 0;
      raw::MapBlock t;
      t.file = "TEX" + std::to_string(i) + ".PNG";
      t.amount = raw::Percent{raw::Percent::Kind::Int, 100, 0};
      t.u_scale = 2.0f;
      m.maps[0] = t;
      f.materials.push_back(m);
    }
    uint32_t x = 1;
    auto rnd = [&x] { return x = x * 1664525u + 1013904223u; };
    constexpr size_t kPoints = 60000, kFaces = 65000;
    for (int k = 0; k < 49; ++k) {
      raw::Object o;
      o.name = "MESH" + std::to_string(k);
      raw::Mesh me;
      me.points.resize(kPoints);
      me.uvs.resize(kPoints);
      for (size_t i = 0; i < kPoints; ++i) {
        me.points[i] =
            glm::vec3(static_cast<float>(i % 300), static_cast<float>(i / 300), static_cast<float>(k));
        me.uvs[i] = glm::vec2(static_cast<float>(i % 300) / 300.0f, static_cast<float>(i / 300) / 200.0f);
      }
      me.faces.resize(kFaces);
      me.smoothing.resize(kFaces);
      raw::MaterialGroup a{"MATERIAL " + std::to_string(k % 50), {}},
          b{"MATERIAL " + std::to_string((k + 1) % 50), {}};
      for (size_t i = 0; i < kFaces; ++i) {
        me.faces[i] =
            raw::Face{static_cast<uint16_t>(rnd() % kPoints), static_cast<uint16_t>(rnd() % kPoints),
                      static_cast<uint16_t>(rnd() % kPoints), 7};
        me.smoothing[i] = 1u << (i % 32);
        (i % 2 ? a : b).faces.push_back(static_cast<uint16_t>(i));
      }
      me.groups = {a, b};
      me.matrix = std::array<float, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
      o.mesh = std::move(me);
      f.objects.push_back(std::move(o));
    }
    f.keyframer = raw::KeyframerHeader{5, "MAXSCENE", 100};
    return w3ds::write3ds(f);
  }();
  return bytes;
}

void readWith(benchmark::State& state, const ReadOptions& opt) {
  const auto& bytes = bigFile();
  size_t materials = 0, points = 0;
  for (auto _ : state) {
    ReadResult r = read3ds(bytes, "big.3ds", opt);
    materials = r.file.materials.size();
    points = 0;
    for (const auto& o : r.file.objects)
      if (o.mesh) points += o.mesh->points.size();
    if (!r.ok || r.diagnostics.hasErrors()) state.SkipWithError("read failed");
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes.size()));
  state.counters["file_MB"] = static_cast<double>(bytes.size()) / 1e6;
  state.counters["materials"] = static_cast<double>(materials);
  state.counters["points"] = static_cast<double>(points);
}

void BM_ReadFull(benchmark::State& state) { readWith(state, ReadOptions{}); }
void BM_ReadMaterialsOnly(benchmark::State& state) { readWith(state, ReadOptions::materialsOnly()); }

// The floor: copying the bytes into a fresh buffer (what any reader that keeps the data pays).
void BM_CopyBaseline(benchmark::State& state) {
  const auto& bytes = bigFile();
  for (auto _ : state) {
    std::vector<uint8_t> copy(bytes.begin(), bytes.end());
    benchmark::DoNotOptimize(copy.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(bytes.size()));
}

BENCHMARK(BM_CopyBaseline)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ReadFull)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ReadMaterialsOnly)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
