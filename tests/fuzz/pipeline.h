#pragma once
// The library calls `phong3ds dump` and `3ds2gltf` make, run in-process on bytes, with the
// checks the mutation test and the fuzz targets apply to every result.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace p3ds::fuzz {

struct Outcome {
  bool ok = false;                      // the input was recognised (read3ds ok)
  size_t diagnostics = 0;               // diagnostics produced (lines a program would print)
  std::string output;                   // the dump JSON / glTF JSON, when produced
  std::vector<std::string> violations;  // broken invariants (empty: all hold)
};

// read3ds (full and materialsOnly) → mapMaterial per material → JSON of each (schema), as
// `phong3ds dump --json` does.
Outcome dumpPipeline(std::span<const uint8_t> bytes, const std::string& filename);
// read3ds → sceneFrom3ds (checked), then, when `convert` is set, convertFile — the whole of
// `3ds2gltf IN -o OUT` but argument parsing — on the bytes written to a private temporary
// folder (.gltf, every 4th call .glb): ok or bad input, never a throw, output only on success.
Outcome gltfPipeline(std::span<const uint8_t> bytes, const std::string& filename, bool convert = true);

// Which stages are compiled in, e.g. "reader+scene" (for the test log).
std::string pipelineStages();

}  // namespace p3ds::fuzz
