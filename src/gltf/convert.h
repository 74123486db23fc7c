#pragma once
// One .3ds / .mli file → one .gltf / .glb: read (reader), build the scene (scene/from3ds), write
// (gltf_writer). Shared by the 3ds2gltf program, its tests and the benchmark.
#include <filesystem>
#include <string>
#include <vector>

#include "core/diag.h"
#include "gltf/gltf_writer.h"
#include "scene/from3ds.h"

namespace p3ds {

struct ConvertOptions {
  std::vector<std::filesystem::path> texture_paths;  // --texture-path, after the model's folder
  bool pretty = true;
};

struct ConvertResult {
  ExitCode code = kExitOk;   // kExitBadInput: not a 3DS/MLI file or unreadable; kExitWriteFailed
  std::string error;         // one line when code != ok
  Diagnostics diagnostics;   // everything the reader, the mapping and the writer said
  From3dsStats scene_stats;
  GltfStats gltf_stats;
  double seconds = 0;
};

// Format from out's extension: ".glb" (any case) → binary, else .gltf. Refuses to write over in.
ConvertResult convertFile(const std::filesystem::path& in, const std::filesystem::path& out,
                          const ConvertOptions& options);

}  // namespace p3ds
