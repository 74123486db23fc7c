#include "converters/3ds2gltf/convert.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#include "core/file.h"
#include "core/name_match.h"
#include "reader/reader.h"
#include "schema/raw_json.h"

namespace fs = std::filesystem;

namespace p3ds {

ConvertResult convertFile(const fs::path& in, const fs::path& out, const ConvertOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ConvertResult r;
  r.diagnostics.setFile(in.string());
  // Read on demand (reader/byte_source.h): the input is never held whole in memory.
  ReadResult rr = read3dsFile(in);
  r.diagnostics.append(rr.diagnostics);
  if (!rr.ok) {
    r.code = kExitBadInput;
    r.error = rr.diagnostics.items().empty() ? in.string() + ": not a 3DS or MLI file"
                                             : rr.diagnostics.items().back().str();
    return r;
  }
  Diagnostics d(in.string());
  // The scene takes the file: each raw mesh (together about the input's size) is freed once its
  // TriMesh is built, so a large file's peak memory is not raw + scene (docs/PERFORMANCE.md).
  const std::vector<raw::Material> raw_materials = rr.file.materials;
  From3dsResult fr = sceneFrom3ds(std::move(rr.file), d);
  fr.scene.source_dir = in.parent_path().string();
  r.scene_stats = fr.stats;

  std::vector<nlohmann::json> source;
  source.reserve(fr.material_source.size());
  for (int i : fr.material_source)
    source.push_back(i >= 0 ? rawMaterialToJson(raw_materials[static_cast<size_t>(i)]) : nlohmann::json());

  GltfOptions go;
  std::string ext = out.extension().string();
  go.binary = equalsNoCase(ext, ".glb");
  go.pretty = options.pretty;
  go.fps = options.fps;
  go.pbr = options.pbr;
  go.texture_folders.push_back(in.parent_path().empty() ? fs::path(".") : in.parent_path());
  for (const fs::path& p : options.texture_paths) go.texture_folders.push_back(p);
  go.texture_tree = options.texture_tree;
  go.inputs.push_back(in);
  GltfWriteResult wr = writeGltf(fr.scene, source, out, go, d);
  r.diagnostics.append(d);
  r.gltf_stats = wr.stats;
  if (!wr.ok) {
    r.code = wr.code;
    r.error = wr.error;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace p3ds
