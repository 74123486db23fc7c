#include "converters/3ds2gltf/convert.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>

#include "core/file.h"
#include "core/paths.h"
#include "reader/reader.h"
#include "schema/raw_json.h"

namespace fs = std::filesystem;

namespace p3ds {

namespace {

// The input's bytes (core/file.h), or the reason in the reader's words (read3dsFile's messages).
bool readInput(const fs::path& in, std::vector<uint8_t>& bytes, std::string& why) {
  const FileStatus st = readWholeFile(in, bytes);
  switch (st.kind) {
    case FileStatus::Kind::Ok:
      return true;
    case FileStatus::Kind::NoSuchFile:
      why = "no such file";
      break;
    case FileStatus::Kind::IsDirectory:
      why = "is a directory, not a 3DS file";
      break;
    case FileStatus::Kind::CannotOpen:
      why = "cannot open the file for reading";
      break;
    case FileStatus::Kind::TooLarge:
    case FileStatus::Kind::ReadFailed:
      why = "read error";
      break;
  }
  return false;
}

}  // namespace

ConvertResult convertFile(const fs::path& in, const fs::path& out, const ConvertOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ConvertResult r;
  r.diagnostics.setFile(in.string());
  std::vector<uint8_t> bytes;
  std::string why;
  ReadResult rr;
  if (readInput(in, bytes, why)) {
    rr = read3ds(bytes, in.string());
  } else {
    rr.diagnostics = Diagnostics(in.string());
    rr.diagnostics.error("", why);
  }
  r.diagnostics.append(rr.diagnostics);
  if (!rr.ok) {
    r.code = kExitBadInput;
    r.error = rr.diagnostics.items().empty() ? in.string() + ": not a 3DS or MLI file"
                                             : rr.diagnostics.items().back().str();
    return r;
  }
  Diagnostics d(in.string());
  From3dsResult fr = sceneFrom3ds(rr.file, d);
  fr.scene.source_dir = in.parent_path().string();
  r.scene_stats = fr.stats;

  std::vector<nlohmann::json> source;
  source.reserve(fr.material_source.size());
  for (int i : fr.material_source)
    source.push_back(i >= 0 ? rawMaterialToJson(rr.file.materials[static_cast<size_t>(i)])
                            : nlohmann::json());

  GltfOptions go;
  std::string ext = out.extension().string();
  go.binary = equalsNoCase(ext, ".glb");
  go.pretty = options.pretty;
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
