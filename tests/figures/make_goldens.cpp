// Writes the golden files of test_golden.cpp into DIR: fig1.png, fig4.png … fig7.png (the
// strips), fig2.png (the plot; needs rsvg-convert) and fig3.md (the table). Run only by
// scripts/update_goldens.sh, whose result is reviewed and committed like any other change;
// figures_tests never writes a golden.
// usage: figures_make_goldens DIR
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "image/image.h"
#include "support.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace p3ds;
  if (argc != 2) {
    std::fprintf(stderr, "usage: figures_make_goldens DIR\n");
    return 1;
  }
  const fs::path dir = argv[1];
  int failed = 0;
  auto report = [&](const std::string& name, const std::string& err) {
    if (err.empty()) {
      std::printf("wrote %s\n", (dir / name).string().c_str());
    } else {
      std::fprintf(stderr, "error: %s: %s\n", (dir / name).string().c_str(), err.c_str());
      ++failed;
    }
  };
  for (int n : figures::test::kStripGoldens) {
    const std::string id = "fig" + std::to_string(n);
    report(id + ".png",
           writePng(dir / (id + ".png"), figures::test::stripGolden(n), {{"phong3ds:golden", id}}, {}, 9));
  }
  ImageF plot;
  std::string err = figures::test::fig2Golden(plot);
  report("fig2.png",
         err.empty() ? writePng(dir / "fig2.png", plot, {{"phong3ds:golden", "fig2"}}, {}, 9) : err);
  report("fig3.md", writeFileAtomic(dir / "fig3.md", figures::test::fig3Golden()));
  return failed ? 2 : 0;
}
