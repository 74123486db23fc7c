// bench_reader: full read vs materials-only read of a large generated .3ds, under Google
// Benchmark (repetitions, statistics), beside the copy of its bytes as the floor. The file
// (~103 MB, bench/big_file.h, the one `phong3ds bench parse` and the scale inputs are made by):
// 50 textured materials, then 49 meshes of 60,000 points with UVs and 65,000 faces. Reports
// bytes/s (MB/s) for both reads.
//   bench_reader [--benchmark_repetitions=N ...]   (Google Benchmark flags)
#include <benchmark/benchmark.h>

#include "bench/big_file.h"
#include "reader/reader.h"

namespace {

using namespace p3ds;

const std::vector<uint8_t>& bigFile() {
  static const std::vector<uint8_t> bytes = bench::makeBigFile(49, 50, bench::MaterialsAt::Start);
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
