// Part "convert": the 3ds2gltf executable against Assimp's command-line tool
// (`assimp export IN OUT.gltf -f gltf2`, Debian assimp-utils) on every corpus file, both as
// whole processes in the same run (start-up, parse, conversion, writing), wall time.
// ratio = Assimp time / 3ds2gltf time (> 1: ours is faster).
#include <cmath>

#include "bench/parts.h"

namespace p3ds::bench {

namespace {

std::filesystem::path findConverter(const BenchOptions& opt) {
  std::error_code ec;
  if (!opt.converter.empty()) return opt.converter;
  const auto self = opt.self_exe.empty() ? selfExe() : opt.self_exe;
  if (!self.empty()) {
    for (const auto& cand :
         {self.parent_path() / "3ds2gltf", self.parent_path() / "../../converters/3ds2gltf/3ds2gltf",
          self.parent_path() / "../converters/3ds2gltf/3ds2gltf"})
      if (std::filesystem::exists(cand, ec)) return std::filesystem::weakly_canonical(cand, ec);
  }
  return onPath("3ds2gltf");
}

void removeOutputs(const std::filesystem::path& dir) {
  std::error_code ec;
  for (auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const auto n = e.path().filename().string();
    if (n.rfind("conv_", 0) == 0) std::filesystem::remove(e.path(), ec);
  }
}

}  // namespace

bool partConvert(Context& c, PartOutput& po) {
  Table t;
  t.title = "Conversion: 3ds2gltf against assimp export -f gltf2";
  t.columns = {
      "file", "KB", "3ds2gltf ms", "assimp ms", "ratio (assimp / ours)", "exit codes (ours, assimp)"};
  const auto conv = findConverter(c.opt);
  const auto assimp = onPath(c.opt.assimp);
  const auto dir = corpusDir(c.opt);
  auto files = corpusFiles(dir);
  if (conv.empty() || assimp.empty() || files.empty()) {
    std::string why = conv.empty()     ? "3ds2gltf not found (build it, or pass --converter)"
                      : assimp.empty() ? "assimp not found on PATH (Debian assimp-utils)"
                                       : "no corpus folder";
    t.notes.push_back("Not measured: " + why + ".");
    po.headlines.push_back("not measured: " + why);
    po.tables.push_back(std::move(t));
    return true;  // an optional part: nothing to compare with is not a failure
  }
  if (c.opt.quick && files.size() > 6) files.resize(6);
  const int reps = c.opt.quick ? 1 : 3;
  double log_sum = 0, sum_ours = 0, sum_assimp = 0;
  int n_ratio = 0, ours_failed = 0, assimp_failed = 0;
  for (const auto& f : files) {
    std::error_code ec;
    const auto kb = static_cast<double>(std::filesystem::file_size(f, ec)) / 1e3;
    std::vector<double> to, ta;
    int so = 0, sa = 0;
    for (int k = 0; k < reps; ++k) {
      removeOutputs(c.tmp);
      const ProcessRun a =
          runProcess({conv.string(), f.string(), "-o", (c.tmp / "conv_ours.gltf").string(), "-q"});
      const ProcessRun b = runProcess(
          {assimp.string(), "export", f.string(), (c.tmp / "conv_assimp.gltf").string(), "-f", "gltf2"});
      to.push_back(a.seconds), ta.push_back(b.seconds);
      so = a.status, sa = b.status;
    }
    removeOutputs(c.tmp);
    const double mo = median(to), ma = median(ta);
    const bool both = so == 0 && sa == 0;
    ours_failed += so != 0;
    assimp_failed += sa != 0;
    if (both) {
      log_sum += std::log(ma / mo);
      ++n_ratio;
      sum_ours += mo, sum_assimp += ma;
    }
    t.rows.push_back({std::filesystem::relative(f, dir).string(), fmtFixed(kb, 1), fmtNum(mo * 1e3),
                      fmtNum(ma * 1e3), both ? fmtNum(ma / mo, 3) : "–",
                      std::to_string(so) + ", " + std::to_string(sa)});
  }
  const double geo = n_ratio ? std::exp(log_sum / n_ratio) : 0;
  t.notes = {"Whole processes, wall time, median of " + std::to_string(reps) +
                 " runs each, run alternately; "
                 "outputs written to a scratch folder and deleted.",
             "Programs: `" + conv.string() + "`, `" + assimp.string() + "`.",
             "Geometric mean of the ratio over the " + std::to_string(n_ratio) +
                 " files both converted: " + fmtNum(geo, 3) + "×; total " + fmtNum(sum_ours, 3) +
                 " s (3ds2gltf) against " + fmtNum(sum_assimp, 3) + " s (assimp)."};
  if (ours_failed)
    t.notes.push_back(std::to_string(ours_failed) +
                      " file(s) refused by 3ds2gltf (non-zero exit: see its exit codes, docs/CLI.md).");
  if (assimp_failed)
    t.notes.push_back(std::to_string(assimp_failed) + " file(s) that assimp failed to export.");
  po.headlines.push_back("3ds2gltf vs assimp export: geometric-mean ratio " + fmtNum(geo, 3) + "× over " +
                         std::to_string(n_ratio) + " files (assimp time / ours)");
  po.tables.push_back(std::move(t));
  return true;
}

}  // namespace p3ds::bench
