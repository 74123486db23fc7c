// Texture files → glTF images (copied next to a .gltf, embedded in a .glb), samplers and
// texture transforms. Only PNG and JPEG are images of core glTF 2.0; anything else, or a file
// not found, leaves the channel out with a warning (docs/GLTF.md §2, Textures).
#include <cerrno>
#include <cmath>
#include <cstring>

#include "core/file.h"
#include "core/paths.h"
#include "gltf/builder.h"
#include "gltf/uv_transform.h"

namespace fs = std::filesystem;

namespace p3ds::gltf {
namespace {

const char* imageMime(const std::vector<uint8_t>& b) {
  if (b.size() >= 8 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return "image/png";
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image/jpeg";
  return nullptr;
}

}  // namespace

int Builder::addImage(const std::string& name, const std::string& where, const std::string& channel) {
  TextureLookup look = resolveTexture(name, opt_.texture_folders);
  if (!look.path) {
    diag_.warn(where, look.message + "; " + channel + " map left out");
    ++result_.stats.textures_missing;
    return -1;
  }
  if (!look.message.empty()) diag_.info(where, look.message);
  const std::string key = look.path->string();
  if (auto it = image_by_path_.find(key); it != image_by_path_.end()) return it->second;

  std::vector<uint8_t> bytes;
  std::string err;
  if (!readFile(*look.path, bytes, err, uint64_t{1} << 30)) {
    diag_.warn(where, "texture '" + name + "': " + err + "; " + channel + " map left out");
    ++result_.stats.textures_missing;
    image_by_path_[key] = -1;
    return -1;
  }
  const char* mime = imageMime(bytes);
  if (!mime) {
    diag_.warn(where, "texture '" + look.path->filename().string() +
                          "' is not PNG or JPEG (the only image formats of core glTF 2.0); " + channel +
                          " map left out");
    ++result_.stats.textures_missing;
    image_by_path_[key] = -1;
    return -1;
  }
  tinygltf::Image img;
  img.mimeType = mime;
  img.name = utf8(look.path->filename().string());
  if (opt_.binary) {
    image_bytes_.push_back(std::move(bytes));  // kept until the BIN chunk is written
    const std::vector<uint8_t>& kept = image_bytes_.back();
    img.bufferView = static_cast<int>(addView(kept.size(), 0, kept.data(), nullptr));
  } else {
    // Copy next to the output under its own name; a different image of the same name → name_2.ext.
    const fs::path dir = out_.parent_path();
    std::string fname = look.path->filename().string();
    for (int k = 2;; ++k) {
      auto it = copied_name_.find(fname);
      if (it == copied_name_.end() || it->second == key) break;
      fs::path f = look.path->filename();
      fname = f.stem().string() + "_" + std::to_string(k) + f.extension().string();
    }
    const fs::path dest = dir / fname;
    if (copied_name_.find(fname) == copied_name_.end() && !sameFile(*look.path, dest)) {
      std::vector<fs::path> inputs = opt_.inputs;
      inputs.push_back(*look.path);
      auto af = std::make_unique<AtomicFile>(dest, inputs);
      if (!af->ok() || !af->write(std::span<const uint8_t>(bytes))) {
        diag_.warn(where, "texture '" + fname + "' could not be copied next to the output: " + af->error() +
                              "; " + channel + " map left out");
        ++result_.stats.textures_missing;
        image_by_path_[key] = -1;
        return -1;
      }
      pending_.push_back({std::move(af)});
      result_.stats.bytes += bytes.size();
    }
    copied_name_[fname] = key;
    img.uri = uriEncode(fname);
  }
  model_.images.push_back(img);
  ++result_.stats.images;
  int idx = static_cast<int>(model_.images.size() - 1);
  image_by_path_[key] = idx;
  return idx;
}

int Builder::addTexture(const TextureMap& map, const std::string& where, const std::string& channel,
                        tinygltf::TextureInfo& info) {
  int image = addImage(map.file, where, channel);
  if (image < 0) return -1;
  int wrap = map.tiling == Tiling::Mirror  ? TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT
             : map.tiling == Tiling::Clamp ? TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE
                                           : TINYGLTF_TEXTURE_WRAP_REPEAT;
  int sampler;
  if (auto it = sampler_by_wrap_.find(wrap); it != sampler_by_wrap_.end()) {
    sampler = it->second;
  } else {
    tinygltf::Sampler s;
    s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    s.wrapS = s.wrapT = wrap;
    model_.samplers.push_back(s);
    sampler = sampler_by_wrap_[wrap] = static_cast<int>(model_.samplers.size() - 1);
  }
  tinygltf::Texture t;
  t.source = image;
  t.sampler = sampler;
  model_.textures.push_back(t);
  info.index = static_cast<int>(model_.textures.size() - 1);
  info.texCoord = 0;
  if (std::optional<KhrTextureTransform> k = khrTextureTransform(map)) {
    auto near = [](float a, float b) { return std::abs(a - b) < 1e-7f; };
    if (!(near(k->offset.x, 0) && near(k->offset.y, 0) && near(k->rotation, 0) && near(k->scale.x, 1) &&
          near(k->scale.y, 1))) {
      tinygltf::Value::Object o;
      o["offset"] = numArray({static_cast<double>(k->offset.x), static_cast<double>(k->offset.y)});
      if (k->rotation != 0.0f) o["rotation"] = tinygltf::Value(static_cast<double>(k->rotation));
      o["scale"] = numArray({static_cast<double>(k->scale.x), static_cast<double>(k->scale.y)});
      info.extensions["KHR_texture_transform"] = tinygltf::Value(std::move(o));
      ext_used_.insert("KHR_texture_transform");
    }
  } else {
    // No T·R·S form: bake the affine into an extra UV set of every primitive using this material.
    auto& bakes = bakes_[current_material_];
    bakes.push_back(toGltfUvSpace(uvAffine(map)));
    info.texCoord = static_cast<int>(bakes.size());
    diag_.info(where, channel + " map: non-uniform tiling with rotation baked into TEXCOORD_" +
                          std::to_string(info.texCoord));
  }
  if (map.blur > 0.0f)
    diag_.info(where, channel + " map blur " + std::to_string(map.blur) + " has no glTF equivalent");
  return info.index;
}

}  // namespace p3ds::gltf
