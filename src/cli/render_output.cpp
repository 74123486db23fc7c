#include "cli/render_output.h"

#include <cstdio>

#include "p3ds/version.h"

namespace p3ds {

ImageMetadata renderMetadata(const Scene& scene, const RenderOptions& options, const RenderStats& stats) {
  char secs[32];
  std::snprintf(secs, sizeof secs, "%.6f", stats.seconds);
  ImageMetadata meta = {{"Software", std::string("phong3ds ") + P3DS_VERSION},
                        {"phong3ds:version", P3DS_VERSION},
                        {"phong3ds:spp", std::to_string(scene.image.spp)},
                        {"phong3ds:seed", std::to_string(options.seed)},
                        {"phong3ds:render_seconds", secs},
                        {"phong3ds:threads", std::to_string(stats.threads)}};
  if (scene.shading == Shading::Vertex) meta.push_back({"phong3ds:shading", "vertex"});
  return meta;
}

std::vector<std::filesystem::path> termPaths(const std::string& prefix, const std::string& ext) {
  return {prefix + "_ambient" + ext, prefix + "_diffuse" + ext, prefix + "_specular" + ext};
}

std::string writeRender(const std::filesystem::path& out, const RenderResult& result,
                        const ImageMetadata& meta, const std::vector<std::filesystem::path>& inputs,
                        const std::string& terms_prefix) {
  std::string e = writeImage(out, result.image, meta, inputs);
  if (!e.empty()) return out.string() + ": " + e;
  if (!terms_prefix.empty()) {
    const auto paths = termPaths(terms_prefix, out.extension().string());
    const ImageF* imgs[3] = {&result.ambient, &result.diffuse, &result.specular};
    for (size_t i = 0; i < 3; ++i) {
      if (imgs[i]->empty()) return paths[i].string() + ": term image not rendered";
      e = writeImage(paths[i], *imgs[i], meta, inputs);
      if (!e.empty()) return paths[i].string() + ": " + e;
    }
  }
  return {};
}

}  // namespace p3ds
