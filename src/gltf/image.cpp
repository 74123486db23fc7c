// Texture files → glTF images (copied next to a .gltf, embedded in a .glb), samplers and
// texture transforms. PNG and JPEG, the images of core glTF 2.0, are carried as they are; any
// other image is converted to PNG by the p3ds-texconv helper (image/texconv.h); a file not found
// or not convertible leaves the channel out with a warning (docs/GLTF.md §2, Textures).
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

bool carriedAsIs(const std::string& format) { return format == "PNG" || format == "JPEG"; }

}  // namespace

const TextureLookup& Builder::lookup(const std::string& name) {
  if (auto it = lookup_by_name_.find(name); it != lookup_by_name_.end()) return it->second;
  TextureSearch search;
  if (!opt_.texture_folders.empty()) search.model_dir = opt_.texture_folders.front();
  search.tree_root = opt_.texture_tree;
  for (size_t i = 1; i < opt_.texture_folders.size(); ++i)
    search.extra_dirs.push_back(opt_.texture_folders[i]);
  return lookup_by_name_.emplace(name, findTexture(name, search)).first->second;
}

void Builder::prepareTextures() {
  std::vector<fs::path> foreign;
  std::set<std::string> seen;
  for (const Material& m : scene_.materials)
    for (MapChannel c : {MapChannel::Diffuse, MapChannel::SelfIllum, MapChannel::Specular})
      if (const auto& map = m.map(c)) {
        const TextureLookup& look = lookup(map->file);
        if (look.path && !carriedAsIs(look.format) && seen.insert(look.path->string()).second)
          foreign.push_back(*look.path);
      }
  if (foreign.empty()) return;  // the helper is started only for an image that needs it
  std::vector<TexconvResult> results = convertTexturesWithHelper(foreign);
  for (size_t i = 0; i < foreign.size(); ++i) converted_[foreign[i].string()] = std::move(results[i]);
}

void Builder::missing(const std::string& name) {
  ++result_.stats.textures_missing;
  if (missing_names_.insert(name).second) result_.stats.missing_names.push_back(name);
}

int Builder::addImage(const std::string& name, const std::string& where, const std::string& channel) {
  const TextureLookup& look = lookup(name);
  if (!look.path) {
    diag_.warn(where, look.message + "; " + channel + " map left out");
    missing(name);
    return -1;
  }
  if (!look.message.empty()) diag_.info(where, look.message);
  const std::string key = look.path->string();
  if (auto it = image_by_path_.find(key); it != image_by_path_.end()) {
    if (it->second < 0)
      missing(name);
    else
      found_names_.insert(name);
    return it->second;
  }
  auto unusable = [&](const std::string& why) {
    diag_.warn(where, why + "; " + channel + " map left out");
    missing(name);
    image_by_path_[key] = -1;
    return -1;
  };

  std::vector<uint8_t> bytes;
  const char* mime = nullptr;
  std::string fname = look.path->filename().string();
  const auto conv = converted_.find(key);
  if (conv != converted_.end()) {
    const TexconvResult& c = conv->second;
    if (!c.ok)
      return unusable("texture '" + name + "' (" + look.format + " file " + key +
                      ") could not be converted to PNG: " + c.error);
    if (!c.warning.empty())
      diag_.warn(where, "texture '" + look.path->filename().string() + "' " + c.warning);
    bytes = c.png;
    mime = "image/png";
    fname = look.path->stem().string() + ".png";
  } else {
    std::string err;
    if (!readFile(*look.path, bytes, err, uint64_t{1} << 30))
      return unusable("texture '" + name + "': " + err);
    mime = imageMime(bytes);
    if (!mime) return unusable("texture '" + look.path->filename().string() + "' is not a PNG or JPEG file");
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
    // A converted image never replaces a file of its source's folder (the output may be written
    // into the texture folder itself, where "wood.png" can sit next to "wood.tga").
    const fs::path dir = out_.parent_path();
    const fs::path base = fname;
    const bool converted = conv != converted_.end();
    for (int k = 2;; ++k) {
      auto it = copied_name_.find(fname);
      const bool taken = it != copied_name_.end() && it->second != key;
      std::error_code ec;
      const bool beside_source = converted && it == copied_name_.end() && fs::exists(dir / fname, ec) &&
                                 sameFile(dir.empty() ? fs::path(".") : dir, look.path->parent_path());
      if (!taken && !beside_source) break;
      fname = base.stem().string() + "_" + std::to_string(k) + base.extension().string();
    }
    const fs::path dest = dir / fname;
    if (copied_name_.find(fname) == copied_name_.end() && (converted || !sameFile(*look.path, dest))) {
      std::vector<fs::path> inputs = opt_.inputs;
      inputs.push_back(*look.path);
      auto af = std::make_unique<AtomicFile>(dest, inputs);
      if (!af->ok() || !af->write(std::span<const uint8_t>(bytes)))
        return unusable("texture '" + fname + "' could not be " + (converted ? "written" : "copied") +
                        " next to the output: " + af->error());
      pending_.push_back({std::move(af)});
      result_.stats.bytes += bytes.size();
    }
    copied_name_[fname] = key;
    img.uri = uriEncode(fname);
  }
  if (conv != converted_.end()) ++result_.stats.converted[conv->second.format];
  found_names_.insert(name);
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

namespace p3ds {

std::string textureSummary(const GltfStats& st) {
  if (st.textures_found == 0 && st.missing_names.empty()) return {};
  std::string s = "textures: " + std::to_string(st.textures_found) + " found";
  for (const auto& [format, n] : st.converted) s += ", " + std::to_string(n) + " converted from " + format;
  if (!st.missing_names.empty()) {
    s += ", " + std::to_string(st.missing_names.size()) + " missing: ";
    for (size_t i = 0; i < st.missing_names.size(); ++i) s += (i ? ", " : "") + st.missing_names[i];
  }
  return s;
}

}  // namespace p3ds
