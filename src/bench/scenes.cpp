// The benchmark's scenes (scenes.h).
#include "bench/scenes.h"

#include <filesystem>

#include "scene/default_view.h"

#if defined(P3DS_BENCH_HAVE_FIGURES)
#include "figures/catalog.h"
#include "figures/figures.h"
#endif

namespace p3ds::bench {

Material figureBaseMaterial() {
  Material m;
  m.name = "base";
  m.shader = Shader::Phong;
  m.ambient = m.diffuse = glm::vec3(0.10f, 0.55f, 0.10f);
  m.specular = glm::vec3(0.9f);
  m.specular_level = 1.0f;
  m.glossiness = 0.3f;
  m.soften = 0.1f;
  return m;
}

Scene benchSwatch(int size) {
  SwatchOptions o;
  o.size = size;
  o.spp = 16;
  return swatchScene(figureBaseMaterial(), o);
}

const std::vector<std::string>& benchFigureScenes() {
  static const std::vector<std::string> s = {"fig1/all.json", "fig4/checker_100.json", "fig5/level_200.json",
                                             "fig6/gloss_075.json", "fig7/soften_030.json"};
  return s;
}

bool loadFigureScene(Context& c, const std::string& rel, int size, Scene& out) {
#if defined(P3DS_BENCH_HAVE_FIGURES)
  std::error_code ec;
  if (!std::filesystem::exists(c.tmp / "checker.png", ec)) {
    const std::string e = figures::writeChecker(c.tmp);
    if (!e.empty()) {
      c.diag.error("checker.png", e);
      return false;
    }
  }
  figures::PanelDef panel;
  panel.scene = rel;
  Diagnostics d(rel);
  if (!figures::loadPanelScene(panel, c.opt.scenes_dir, c.tmp, out, d)) {
    for (const auto& item : d.items()) c.diag.add(item.severity, item.offset, item.where, item.message);
    return false;
  }
  figures::overrideImage(out, size, 0);
  return true;
#else
  (void)size, (void)out;
  c.diag.error(rel, "figure scenes need the figures module (not built)");
  return false;
#endif
}

}  // namespace p3ds::bench
