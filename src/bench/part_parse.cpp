// Part "parse": materials-only against full parse (reader/reader.h ReadOptions), in MB/s
// (10^6 bytes per second).
//
// The big file is built in memory by bench/big_file.h (the project's own chunk writer): 200
// materials with texture maps, then 48 meshes of 60,000 vertices and 65,000 faces with UVs,
// smoothing groups, a material group and a matrix — the shape of docs/PERFORMANCE.md's 100 MB file. A
// materials-only read walks the mesh chunks by their lengths without decoding them, so its
// cost is the chunk walk of the top levels plus the materials; the "touch every byte" row is
// the memory-bandwidth floor for any reader that looks at all the data.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "bench/big_file.h"
#include "bench/parts.h"
#include "core/file.h"
#include "reader/reader.h"

namespace p3ds::bench {

bool partParse(Context& c, PartOutput& po) {
  const bool quick = c.opt.quick;
  const int meshes = quick ? 10 : 48, materials = 200;
  c.say("parse: building the " + std::string(quick ? "≈ 21" : "≥ 100") + " MB file with writer3ds");
  const auto tg = std::chrono::steady_clock::now();
  const std::vector<uint8_t> big = makeBigFile(meshes, materials, MaterialsAt::Start);
  const double gen = secondsSince(tg);
  const double mb = static_cast<double>(big.size()) / 1e6;
  bool ok = true;

  Table t;
  t.title = "Parse throughput: generated file";
  t.columns = {"input", "MB", "what", "time ms", "MB/s", "result"};
  uint64_t sink = 0;
  const int reps = quick ? 3 : 7;
  const double touch = timeMedian(reps, [&] {
    uint64_t s = 0;
    for (size_t i = 0; i + 8 <= big.size(); i += 8) {
      uint64_t v;
      std::memcpy(&v, &big[i], 8);
      s += v;
    }
    sink += s;
  });
  size_t mat_count = 0, obj_count = 0, faces = 0;
  const double mat_only = timeMedian(
      reps,
      [&] {
        ReadResult r = read3ds(big, "bench_big.3ds", ReadOptions::materialsOnly());
        mat_count = r.file.materials.size();
        obj_count = r.file.objects.size();
        ok = ok && r.ok;
      },
      1);
  const double full = timeMedian(quick ? 1 : 3, [&] {
    ReadResult r = read3ds(big, "bench_big.3ds");
    faces = 0;
    for (const auto& ob : r.file.objects)
      if (ob.mesh) faces += ob.mesh->faces.size();
    ok = ok && r.ok && !r.diagnostics.hasErrors();
  });
  const std::string name = "generated (" + std::to_string(meshes) + " meshes × 60k vertices, " +
                           std::to_string(materials) + " materials)";
  t.rows.push_back(
      {name, fmtFixed(mb, 1), "touch every byte (floor)", fmtNum(touch * 1e3), fmtNum(mb / touch, 4), ""});
  t.rows.push_back(
      {name, fmtFixed(mb, 1), "materials only", fmtNum(mat_only * 1e3), fmtNum(mb / mat_only, 4),
       std::to_string(mat_count) + " materials, " + std::to_string(obj_count) + " objects decoded"});
  t.rows.push_back({name, fmtFixed(mb, 1), "full parse", fmtNum(full * 1e3), fmtNum(mb / full, 4),
                    std::to_string(faces) + " faces"});
  t.notes = {"Generated in memory by writer3ds in " + fmtFixed(gen, 2) + " s (" + std::to_string(big.size()) +
                 " bytes); times are medians of " + std::to_string(reps) + " runs (full parse: " +
                 std::to_string(quick ? 1 : 3) + "), one thread, from memory (no file I/O).",
             "Target: materials-only parse of 100 MB in < 50 ms."};
  if (mat_count != static_cast<size_t>(materials)) {
    c.diag.error("parse", "materials-only read found " + std::to_string(mat_count) + " materials, expected " +
                              std::to_string(materials));
    ok = false;
  }
  po.headlines.push_back("materials-only parse of " + fmtFixed(mb, 1) + " MB: " + fmtNum(mat_only * 1e3) +
                         " ms (" + fmtNum(mb / mat_only, 4) + " MB/s); full parse " + fmtNum(full * 1e3) +
                         " ms (" + fmtNum(mb / full, 3) + " MB/s); " + fmtNum(full / mat_only, 3) +
                         "× less time for materials only");
  po.tables.push_back(std::move(t));

  // The corpus.
  const auto dir = corpusDir(c.opt);
  auto files = corpusFiles(dir);
  Table ct;
  ct.title = "Parse throughput: corpus";
  ct.columns = {
      "file",     "KB", "materials", "objects", "materials only µs", "full µs", "materials only MB/s",
      "full MB/s"};
  if (files.empty()) {
    ct.notes.push_back("No corpus folder (../shared/corpus or --corpus): not measured.");
  } else {
    double sum_mat = 0, sum_full = 0, sum_mb = 0;
    for (const auto& f : files) {
      std::vector<uint8_t> bytes;
      std::string err;
      if (!readFile(f, bytes, err)) {
        c.diag.warn(f.string(), err);
        continue;
      }
      const double fmb = static_cast<double>(bytes.size()) / 1e6;
      size_t nm = 0, no = 0;
      auto once = [&](const ReadOptions& ro) {
        ReadResult r = read3ds(bytes, f.filename().string(), ro);
        nm = std::max(nm, r.file.materials.size());
        no = std::max(no, r.file.objects.size());
      };
      // Repeat small files so each measurement lasts ≥ ~10 ms (quick: ≥ ~2 ms).
      const double target = quick ? 0.002 : 0.01;
      auto measure = [&](const ReadOptions& ro) {
        const auto t0 = std::chrono::steady_clock::now();
        once(ro);
        const double one = std::max(secondsSince(t0), 1e-7);
        const int n = static_cast<int>(std::clamp(target / one, 1.0, 2000.0));
        return timeMedian(3,
                          [&] {
                            for (int k = 0; k < n; ++k) once(ro);
                          }) /
               n;
      };
      const double tm = measure(ReadOptions::materialsOnly()), tf = measure(ReadOptions{});
      sum_mat += tm, sum_full += tf, sum_mb += fmb;
      ct.rows.push_back({std::filesystem::relative(f, dir).string(),
                         fmtFixed(static_cast<double>(bytes.size()) / 1e3, 1), std::to_string(nm),
                         std::to_string(no), fmtNum(tm * 1e6), fmtNum(tf * 1e6), fmtNum(fmb / tm, 4),
                         fmtNum(fmb / tf, 4)});
    }
    ct.rows.push_back({"all " + std::to_string(files.size()) + " files", fmtFixed(sum_mb * 1e3, 1), "", "",
                       fmtNum(sum_mat * 1e6), fmtNum(sum_full * 1e6), fmtNum(sum_mb / sum_mat, 4),
                       fmtNum(sum_mb / sum_full, 4)});
    ct.notes.push_back(
        "From memory, one thread; each time the median of 3 measurements of enough repetitions to last ≥ 10 "
        "ms.");
    po.headlines.push_back("corpus (" + std::to_string(files.size()) + " files, " + fmtFixed(sum_mb, 2) +
                           " MB): materials only " + fmtNum(sum_mb / sum_mat, 4) + " MB/s, full " +
                           fmtNum(sum_mb / sum_full, 4) + " MB/s");
  }
  po.tables.push_back(std::move(ct));
  if (sink == 42) std::fprintf(stderr, " ");  // keep the checksum loop
  return ok;
}

}  // namespace p3ds::bench
