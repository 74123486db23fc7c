#pragma once
// The 3ds2gltf pipeline for one file: .3ds / .mli → read (reader) → scene (scene/from3ds) →
// .gltf / .glb (gltf/gltf_writer.h). The gltf module maps a canonical scene to glTF; driving the
// pipeline is the program's job, so it lives here (library p3ds::convert: the program, its tests
// and the fuzzers' in-process pipeline).
#include <filesystem>
#include <string>
#include <vector>

#include "core/diag.h"
#include "gltf/gltf_writer.h"
#include "scene/from3ds.h"

namespace p3ds {

struct ConvertOptions {
  std::vector<std::filesystem::path> texture_paths;  // --texture-path, after the model's folder
  std::filesystem::path texture_tree;                // tree mode: the input tree, searched for textures
  bool pretty = true;
  double fps = 30.0;              // --fps: frames per second of the keyframer's animation
  PbrMode pbr = PbrMode::Fitted;  // --pbr fitted|formulas (gltf/gltf_writer.h)
};

struct ConvertResult {
  ExitCode code = kExitOk;  // kExitBadInput: not a 3DS/MLI file or unreadable; kExitWriteFailed
  std::string error;        // one line when code != ok
  Diagnostics diagnostics;  // everything the reader, the mapping and the writer said
  From3dsStats scene_stats;
  GltfStats gltf_stats;
  double seconds = 0;
};

// Format from out's extension: ".glb" (any case) → binary, else .gltf. Refuses to write over in.
ConvertResult convertFile(const std::filesystem::path& in, const std::filesystem::path& out,
                          const ConvertOptions& options);

}  // namespace p3ds
