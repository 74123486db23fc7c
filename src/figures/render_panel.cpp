// One panel through the tracer (tracer/render.h), with its term images (figure 1 and the tests
// need each term alone, before the clamp).
#include "figures/figures.h"
#include "tracer/render.h"

namespace p3ds::figures {

std::string renderPanel(const Scene& scene, int threads, PanelImages& out) {
  RenderOptions ro;
  ro.threads = threads;
  ro.terms = true;
  RenderResult rr;
  Diagnostics diag;
  if (!render(scene, ro, rr, diag)) {
    for (const auto& d : diag.items())
      if (d.severity == Severity::Error) return d.str();
    return "the tracer failed";
  }
  // A texture that cannot be loaded is a warning for the tracer, but a figure without its map
  // would be wrong: fail instead.
  for (const auto& d : diag.items())
    if (d.severity != Severity::Info) return d.str();
  out.total = std::move(rr.image);
  out.ambient = std::move(rr.ambient);
  out.diffuse = std::move(rr.diffuse);
  out.specular = std::move(rr.specular);
  out.coverage = std::move(rr.coverage);
  return {};
}

}  // namespace p3ds::figures
