// The model assembled and written: tinygltf serialises the model (its implementation is
// compiled here, so its internal serialisers are callable), the buffer and the material extras
// are added to the same JSON document, the GLB container is written by hand, and every file is
// committed in order (images, .bin, then the .gltf/.glb that refers to them).
// clang-format off
#define TINYGLTF_IMPLEMENTATION
#include "gltf/tinygltf.h"  // first: see tinygltf.h
// clang-format on

#include <algorithm>
#include <cstdint>

#include "gltf/builder.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace p3ds {
namespace gltf {

GltfWriteResult Builder::run() {
  result_.ok = true;
  model_.asset.version = "2.0";
  model_.asset.generator = "phong3ds 3ds2gltf";
  prepareTextures();
  for (size_t i = 0; i < scene_.materials.size(); ++i) addMaterial(i);
  result_.stats.textures_found = found_names_.size();
  if (scene_.nodes.empty()) {
    for (size_t i = 0; i < scene_.meshes.size(); ++i) addMesh(i);
    addCamera();
    addFreeLights(nullptr);
  } else {
    addNodes();
  }
  if (!root_nodes_.empty()) {
    tinygltf::Scene sc;
    sc.nodes = root_nodes_;
    model_.scenes.push_back(sc);
    model_.defaultScene = 0;
  }
  if (scene_.master_scale != 1.0f) {
    tinygltf::Value::Object ex;
    ex["master_scale_3ds"] = tinygltf::Value(static_cast<double>(scene_.master_scale));
    model_.asset.extras = tinygltf::Value(std::move(ex));
  }
  model_.extensionsUsed.assign(ext_used_.begin(), ext_used_.end());

  const fs::path bin_path = binPath();
  if (!write_ok_) return fail(kExitWriteFailed, bin_path.string() + ": " + bin_file_->error()), result_;
  const size_t bin_bytes = binPadded();
  if (bin_file_ && bin_bytes > bin_size_) {  // .bin: pad to 4 like the byteLength says
    static const uint8_t zeros[4] = {0, 0, 0, 0};
    if (!bin_file_->write(std::span<const uint8_t>(zeros, bin_bytes - bin_size_)))
      return fail(kExitWriteFailed, bin_path.string() + ": " + bin_file_->error()), result_;
  }
  if (bin_file_) result_.stats.bytes += bin_bytes;

  // tinygltf serialises the model but not the buffer: its 2.7 writers know only data: URIs or
  // their own files for buffers, and for .glb its stream writer would copy the whole buffer
  // three times (measured: 40 % of the time on a 5 MB mesh). So we call its serialiser for the
  // model and the images directly (this file compiles tinygltf's implementation, so its
  // internal functions are visible here; no ostream, no locale), add the one buffer to the same
  // JSON document, and write the GLB container ourselves (glTF 2.0 spec §4.4: header, JSON
  // chunk padded with spaces, BIN chunk). The image step is what WriteGltfSceneToStream does
  // with no image writer installed: each image keeps its uri (.gltf) or bufferView (.glb).
  const bool pretty = opt_.pretty && !opt_.binary;
  std::string text;
  try {
    json doc;
    tinygltf::SerializeGltfModel(&model_, doc);
    // tinygltf writes an object with no members as null (its default JSON value), and glTF wants
    // an object: a node with no name, transform, mesh or children (a nameless dummy at the
    // origin), say. Every top-level array of glTF is one of objects or of strings.
    for (auto& [key, value] : doc.items())
      if (value.is_array())
        for (json& e : value)
          if (e.is_null()) e = json::object();
    if (json* mats = doc.contains("materials") ? &doc["materials"] : nullptr)
      for (size_t i = 0; i < material_extras_.size() && i < mats->size(); ++i)
        (*mats)[i]["extras"] = std::move(material_extras_[i]);
    if (!model_.images.empty()) {
      json images = json::array();
      for (const tinygltf::Image& im : model_.images) {
        json o;
        tinygltf::SerializeGltfImage(im, im.uri, o);
        images.push_back(std::move(o));
      }
      doc["images"] = std::move(images);
    }
    if (bin_bytes > 0) {
      json buf = {{"byteLength", bin_bytes}};
      if (!opt_.binary) buf["uri"] = uriEncode(bin_path.filename().string());
      doc["buffers"] = json::array({std::move(buf)});
    }
    text = doc.dump(pretty ? 2 : -1);
  } catch (const std::exception& e) {
    return fail(kExitWriteFailed, out_.string() + ": the glTF JSON could not be written: " + e.what()),
           result_;
  }
  std::string head;  // .glb: header + JSON chunk header (+ JSON, padded) ... BIN chunk header
  if (opt_.binary) {
    while (text.size() % 4) text.push_back(' ');
    auto u32 = [](std::string& o, uint32_t v) {
      for (int k = 0; k < 4; ++k) o.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
    };
    const uint64_t total = 12 + 8 + text.size() + (bin_bytes == 0 ? 0 : 8 + bin_bytes);
    if (total > UINT32_MAX)
      return fail(kExitWriteFailed, out_.string() + ": more than 4 GiB, too big for .glb"), result_;
    u32(head, 0x46546C67);  // "glTF"
    u32(head, 2);
    u32(head, static_cast<uint32_t>(total));
    u32(head, static_cast<uint32_t>(text.size()));
    u32(head, 0x4E4F534A);  // "JSON"
    text.insert(0, head);
    if (bin_bytes > 0) {
      u32(text, static_cast<uint32_t>(bin_bytes));
      u32(text, 0x004E4942);  // "BIN\0"
    }
  }
  AtomicFile main_file(out_, opt_.inputs);
  if (!main_file.ok() || !main_file.write(text) ||
      (opt_.binary && bin_bytes > 0 && !writeGlbViews(main_file)))
    return fail(kExitWriteFailed, out_.string() + ": " + main_file.error()), result_;
  result_.stats.bytes += text.size() + (opt_.binary ? bin_bytes : 0);
  // Commit: images, then .bin, then the .gltf/.glb that refers to them.
  for (auto& p : pending_)
    if (!p.file->commit())
      return fail(kExitWriteFailed, p.file->destination().string() + ": " + p.file->error()), result_;
  if (bin_file_ && !bin_file_->commit())
    return fail(kExitWriteFailed, bin_path.string() + ": " + bin_file_->error()), result_;
  if (!main_file.commit()) return fail(kExitWriteFailed, out_.string() + ": " + main_file.error()), result_;
  result_.stats.materials = model_.materials.size();
  return result_;
}

}  // namespace gltf

GltfWriteResult writeGltf(const Scene& scene, const std::vector<json>& source_3ds, const fs::path& out,
                          const GltfOptions& options, Diagnostics& diag) {
  gltf::Builder b(scene, source_3ds, out, options, diag);
  return b.run();
}

}  // namespace p3ds
