// Scene → glTF 2.0 through tinygltf (this is the only file that includes tiny_gltf.h).
// Formulas and their sources are in docs/GLTF.md; in short:
//  - baseColorFactor = sRGB→linear(diffuse) (glTF factors are linear, 3ds colours are display
//    values: reference/phong_semantics.md §4.4), × (1 − self_illum) as 3ds Max dims diffuse;
//    alpha = opacity.
//  - roughness = sqrt(α), α = sqrt(2/(n_B + 2)) — the Blinn–Phong ↔ Beckmann equivalence
//    (Walter et al. 2007, "Microfacet models for refraction", §5.2), n_B = 4·n for Phong
//    (a Phong lobe of exponent n ≈ a Blinn lobe of 4n) and n for Blinn; r = sqrt(α) because
//    glTF's roughness is perceptual (α = r²).
//  - KHR_materials_specular: specularColorFactor = linear(specular), specularFactor =
//    min(specular_level, 1): an approximation (Phong's level is a lobe height, not an F0).
//  - emissive: mono self-illum si → si · linear(diffuse); colour mode → linear(colour).
// tinygltf 2.7 (Debian) ships its implementation as a shared library built with stb_image; we
// compile our own copy here without any image codec (images are copied or embedded as bytes,
// never decoded), so nothing else in the process needs stb.
// POSIX I/O first: tiny_gltf.h includes nlohmann/json.hpp under "visibility push(hidden)", and
// a libc function first declared there would be a hidden (unlinkable) reference.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "gltf/gltf_writer.h"

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/paths.h"
#include "model/mapping.h"
#include "model/shading.h"
#include "schema/phong_json.h"
#include "schema/raw_json.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace p3ds {

double srgbToLinear(double c) {
  if (!(c > 0.0)) return 0.0;
  if (c >= 1.0) return 1.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double roughnessFromBlinnExponent(double n_B) {
  if (!(n_B > 0.0) || !std::isfinite(n_B)) return 1.0;
  double alpha = std::sqrt(2.0 / (n_B + 2.0));
  return std::clamp(std::sqrt(alpha), 0.0, 1.0);
}

namespace {

float lin(float c) { return static_cast<float>(srgbToLinear(static_cast<double>(c))); }
float clamp01(float v) { return std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f; }

}  // namespace

PbrApprox pbrApproximation(const Material& m) {
  PbrApprox p{};
  const float si = clamp01(m.self_illum);
  const bool color_si = m.self_illum_color.has_value();
  const float dim = color_si ? 1.0f : 1.0f - si;
  for (int i = 0; i < 3; ++i) {
    p.base_color[i] = clamp01(lin(clamp01(m.diffuse[i])) * dim);
    p.specular_color[i] = lin(clamp01(m.specular[i]));
    p.emissive[i] = color_si ? lin(clamp01((*m.self_illum_color)[i])) : clamp01(si * lin(clamp01(m.diffuse[i])));
  }
  p.base_color[3] = clamp01(m.opacity);
  p.metallic = 0.0f;
  double n = specularExponent(m);
  if (!std::isfinite(n) || n < 1.0) n = 1.0;
  const double n_B = m.shader == Shader::Phong ? 4.0 * n : n;  // a Phong lobe n ≈ a Blinn lobe 4n
  p.roughness = static_cast<float>(roughnessFromBlinnExponent(n_B));
  p.specular_factor = std::isfinite(m.specular_level) ? std::clamp(m.specular_level, 0.0f, 1.0f) : 0.0f;
  p.blend = p.base_color[3] < 1.0f;
  return p;
}

namespace {

// Names in a .3ds are arbitrary bytes; glTF JSON must be UTF-8 (and nlohmann's dump throws on
// anything else). Every string goes through schema/raw_json.h jsonText (valid UTF-8 kept, other
// bytes read as Latin-1).
std::string utf8(const std::string& s) { return jsonText(s); }

bool isAscii(const std::string& s) {
  for (char c : s)
    if (static_cast<unsigned char>(c) >= 0x80) return false;
  return true;
}

// What storing `j` as a tinygltf::Value and tinygltf's own Value → JSON step (ValueToJson)
// would make of it, done in place in one pass. The material extras are large (the whole
// source_3ds reading) and that round trip deep-copied every level several times (measured: most
// of the JSON time of a 5-material file). Same result, rule by rule: strings and keys through
// utf8(); integers in int32 range stay integers, others become doubles; nulls (and anything
// else tinygltf cannot hold) are dropped — returns false — but still take their key (a map
// emplace: the first key wins after utf8()); an array or object left empty becomes null.
// Done in place (no copy of a level): utf8() leaves valid UTF-8 as it is, so an ASCII string or
// key needs no work, and an object whose keys are all unchanged keeps its order and cannot have
// two keys made equal; only an object with a key utf8() changes is rebuilt.
bool asTinygltfWritesIt(json& j) {
  switch (j.type()) {
    case json::value_t::boolean:
    case json::value_t::number_float: return true;
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: {
      const auto v = j.get<int64_t>();
      if (v >= INT32_MIN && v <= INT32_MAX) j = static_cast<int>(v);
      else j = static_cast<double>(v);
      return true;
    }
    case json::value_t::string: {
      const std::string& s = j.get_ref<const std::string&>();
      if (!isAscii(s)) j = utf8(s);
      return true;
    }
    case json::value_t::array: {
      json::array_t& a = j.get_ref<json::array_t&>();
      size_t kept = 0;
      for (size_t i = 0; i < a.size(); ++i)
        if (asTinygltfWritesIt(a[i])) {
          if (kept != i) a[kept] = std::move(a[i]);
          ++kept;
        }
      a.erase(a.begin() + static_cast<std::ptrdiff_t>(kept), a.end());
      if (a.empty()) j = nullptr;  // null until something is kept, as in tinygltf
      return true;
    }
    case json::value_t::object: {
      json::object_t& o = j.get_ref<json::object_t&>();
      bool keys_kept = true;
      for (const auto& kv : o)
        if (!isAscii(kv.first) && utf8(kv.first) != kv.first) keys_kept = false;
      if (keys_kept) {
        for (auto it = o.begin(); it != o.end();) {
          if (asTinygltfWritesIt(it->second)) ++it;
          else it = o.erase(it);
        }
        if (o.empty()) j = nullptr;
        return true;
      }
      json out;
      std::set<std::string> taken;
      for (auto it = j.begin(); it != j.end(); ++it) {
        std::string key = utf8(it.key());
        if (!taken.insert(key).second) continue;
        if (asTinygltfWritesIt(it.value())) out[key] = std::move(it.value());
      }
      j = std::move(out);
      return true;
    }
    default: return false;
  }
}

json fromValue(const tinygltf::Value& v) {
  switch (v.Type()) {
    case tinygltf::BOOL_TYPE: return v.Get<bool>();
    case tinygltf::INT_TYPE: return v.Get<int>();
    case tinygltf::REAL_TYPE: return v.Get<double>();
    case tinygltf::STRING_TYPE: return v.Get<std::string>();
    case tinygltf::ARRAY_TYPE: {
      json a = json::array();
      for (size_t i = 0; i < v.ArrayLen(); ++i) a.push_back(fromValue(v.Get(static_cast<int>(i))));
      return a;
    }
    case tinygltf::OBJECT_TYPE: {
      json o = json::object();
      for (const std::string& k : v.Keys()) o[k] = fromValue(v.Get(k));
      return o;
    }
    default: return nullptr;
  }
}

tinygltf::Value numArray(std::initializer_list<double> xs) {
  tinygltf::Value::Array a;
  for (double x : xs) a.emplace_back(x);
  return tinygltf::Value(std::move(a));
}

std::string uriEncode(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string o;
  for (unsigned char c : s) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
        c == '.' || c == '~') {
      o.push_back(static_cast<char>(c));
    } else {
      o.push_back('%');
      o.push_back(hex[c >> 4]);
      o.push_back(hex[c & 15]);
    }
  }
  return o;
}

const char* imageMime(const std::vector<uint8_t>& b) {
  if (b.size() >= 8 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return "image/png";
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image/jpeg";
  return nullptr;
}

// An image's bytes with open/fstat/read: core's readFile goes through an std::ifstream, whose
// first use in a process sets up the locale (facets, messages) — a cost of the same order as a
// small conversion's whole writer. Same messages as readFile.
bool readImageFile(const fs::path& path, std::vector<uint8_t>& out, std::string& error, uint64_t max_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = errno == EISDIR ? "is a directory" : std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    error = S_ISDIR(st.st_mode) ? "is a directory" : "cannot read";
    ::close(fd);
    return false;
  }
  if (static_cast<uint64_t>(st.st_size) > max_bytes) {
    error = "file of " + std::to_string(st.st_size) + " bytes is larger than the limit of " + std::to_string(max_bytes);
    ::close(fd);
    return false;
  }
  out.resize(static_cast<size_t>(st.st_size));
  size_t got = 0;
  while (got < out.size()) {
    const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  if (got != out.size()) {
    error = "cannot read";
    return false;
  }
  return true;
}

struct PendingFile {
  std::unique_ptr<AtomicFile> file;
};

class Builder {
 public:
  Builder(const Scene& scene, const std::vector<json>& source, const fs::path& out, const GltfOptions& opt,
          Diagnostics& diag)
      : scene_(scene), source_(source), out_(out), opt_(opt), diag_(diag) {}

  GltfWriteResult run();

 private:
  // The binary buffer is never held whole in memory (a 70k-face file's 5 MB buffer cost a
  // zero-fill, page faults on first touch and a copy into the file). Each view is produced by
  // `fill` into a staging block reused from view to view, then: .gltf — written to the .bin at
  // once; .glb — produced again after the JSON, since the BIN chunk comes last. `direct` views
  // (bytes already in memory and alive until run() ends) are written from there.
  using ViewFill = std::function<void(uint8_t*)>;
  // Adds a buffer view of `bytes` at the next 4-aligned offset. If need_bytes, *produced points
  // at its bytes until the next addView (for accessor bounds).
  size_t addView(size_t bytes, int target, const uint8_t* direct, ViewFill fill, bool need_bytes = false,
                 const uint8_t** produced = nullptr);
  const uint8_t* produce(size_t bytes, const ViewFill& fill);
  bool writeGlbViews(AtomicFile& f);
  size_t binPadded() const { return (bin_size_ + 3) & ~size_t{3}; }
  fs::path binPath() const { return out_.parent_path() / (out_.stem().string() + ".bin"); }
  int addAccessorVec(size_t view, int type, size_t count, const float* data, int comps);
  int addImage(const std::string& name, const std::string& where, const std::string& channel);
  int addTexture(const TextureMap& map, const std::string& where, const std::string& channel,
                 tinygltf::TextureInfo& info);
  void addMaterial(size_t i);
  void addMesh(size_t i);
  void addCamera();
  bool fail(ExitCode code, std::string msg) {
    result_.ok = false;
    result_.code = code;
    result_.error = std::move(msg);
    return false;
  }

  struct PendingView {
    size_t bytes, pad;  // pad: zero bytes before it (4-byte alignment)
    const uint8_t* direct;
    ViewFill fill;
  };

  const Scene& scene_;
  const std::vector<json>& source_;
  fs::path out_;
  const GltfOptions& opt_;
  Diagnostics& diag_;
  tinygltf::Model model_;
  size_t bin_size_ = 0;                  // end of the last view
  std::vector<PendingView> views_;       // .glb: views to produce after the JSON
  std::unique_ptr<AtomicFile> bin_file_;  // .gltf: the .bin, written view by view
  bool write_ok_ = true;
  std::unique_ptr<uint8_t[]> stage_;
  size_t stage_cap_ = 0;
  std::set<std::string> ext_used_;
  std::map<std::string, int> image_by_path_;  // resolved path → image index (or -1: unusable)
  std::map<std::string, std::string> copied_name_;  // output file name → source path
  std::map<int, int> sampler_by_wrap_;
  std::vector<PendingFile> pending_;  // images to commit (gltf)
  std::vector<std::vector<uint8_t>> image_bytes_;  // glb: image bytes until the BIN chunk is written
  std::vector<bool> mat_has_texture_;
  std::vector<json> material_extras_;  // materials[i].extras, as tinygltf would write them
  std::map<size_t, std::vector<UvAffine>> bakes_;  // material → affines of TEXCOORD_1, _2, ...
  size_t current_material_ = 0;
  std::map<std::string, int> baked_accessor_;
  GltfWriteResult result_;
};

size_t Builder::addView(size_t bytes, int target, const uint8_t* direct, ViewFill fill, bool need_bytes,
                        const uint8_t** produced) {
  const size_t offset = (bin_size_ + 3) & ~size_t{3};
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = bytes;
  v.target = target;
  model_.bufferViews.push_back(v);
  const size_t pad = offset - bin_size_;
  bin_size_ = offset + bytes;
  const bool stream = !opt_.binary;  // .gltf: the .bin is written now, view by view
  const uint8_t* data = direct;
  if (!direct && (stream || need_bytes)) data = produce(bytes, fill);
  if (produced) *produced = data;
  if (stream && write_ok_) {
    static const uint8_t zeros[4] = {0, 0, 0, 0};
    if (!bin_file_) bin_file_ = std::make_unique<AtomicFile>(binPath(), opt_.inputs);
    write_ok_ = bin_file_->ok() && (pad == 0 || bin_file_->write(std::span<const uint8_t>(zeros, pad))) &&
                bin_file_->write(std::span<const uint8_t>(data, bytes));
  }
  if (!stream) views_.push_back({bytes, pad, direct, std::move(fill)});
  return model_.bufferViews.size() - 1;
}

const uint8_t* Builder::produce(size_t bytes, const ViewFill& fill) {
  if (bytes > stage_cap_) {
    // Uninitialised on purpose: every byte is written by fill (zeroing first would touch every
    // page twice).
    stage_.reset(new uint8_t[bytes]);
    stage_cap_ = bytes;
  }
  fill(stage_.get());
  return stage_.get();
}

bool Builder::writeGlbViews(AtomicFile& f) {
  static const uint8_t zeros[4] = {0, 0, 0, 0};
  for (const PendingView& v : views_) {
    if (v.pad && !f.write(std::span<const uint8_t>(zeros, v.pad))) return false;
    const uint8_t* data = v.direct ? v.direct : produce(v.bytes, v.fill);
    if (!f.write(std::span<const uint8_t>(data, v.bytes))) return false;
  }
  const size_t tail = binPadded() - bin_size_;
  return tail == 0 || f.write(std::span<const uint8_t>(zeros, tail));
}

// Bounds of `count` tuples of C floats. Kept in float: every value is a float, so the float
// minimum and maximum are exactly the double ones the accessor stores (same comparisons, same
// choice between −0 and +0), at a fraction of the cost.
template <int C>
void floatBounds(const float* data, size_t count, double* mn_out, double* mx_out) {
  float mn[C], mx[C];
  for (int c = 0; c < C; ++c) mn[c] = INFINITY, mx[c] = -INFINITY;
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < C; ++c) {
      const float v = data[i * C + static_cast<size_t>(c)];
      assert(std::isfinite(v));
      mn[c] = std::min(mn[c], v);
      mx[c] = std::max(mx[c], v);
    }
  for (int c = 0; c < C; ++c) mn_out[c] = static_cast<double>(mn[c]), mx_out[c] = static_cast<double>(mx[c]);
}

int Builder::addAccessorVec(size_t view, int type, size_t count, const float* data, int comps) {
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(view);
  a.byteOffset = 0;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = count;
  a.type = type;
  std::vector<double> mn(static_cast<size_t>(comps)), mx(static_cast<size_t>(comps));
  if (comps == 3) floatBounds<3>(data, count, mn.data(), mx.data());
  else if (comps == 2) floatBounds<2>(data, count, mn.data(), mx.data());
  else {
    std::fill(mn.begin(), mn.end(), INFINITY);
    std::fill(mx.begin(), mx.end(), -INFINITY);
    for (size_t i = 0; i < count; ++i)
      for (int c = 0; c < comps; ++c) {
        double v = static_cast<double>(data[i * static_cast<size_t>(comps) + static_cast<size_t>(c)]);
        assert(std::isfinite(v));
        mn[static_cast<size_t>(c)] = std::min(mn[static_cast<size_t>(c)], v);
        mx[static_cast<size_t>(c)] = std::max(mx[static_cast<size_t>(c)], v);
      }
  }
  a.minValues = std::move(mn);
  a.maxValues = std::move(mx);
  model_.accessors.push_back(std::move(a));
  return static_cast<int>(model_.accessors.size() - 1);
}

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
  if (!readImageFile(*look.path, bytes, err, uint64_t{1} << 30)) {
    diag_.warn(where, "texture '" + name + "': " + err + "; " + channel + " map left out");
    ++result_.stats.textures_missing;
    image_by_path_[key] = -1;
    return -1;
  }
  const char* mime = imageMime(bytes);
  if (!mime) {
    diag_.warn(where, "texture '" + look.path->filename().string() +
                          "' is not PNG or JPEG (the only image formats of core glTF 2.0); " + channel + " map left out");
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
        diag_.warn(where, "texture '" + fname + "' could not be copied next to the output: " + af->error() + "; " +
                              channel + " map left out");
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
    diag_.info(where, channel + " map: non-uniform tiling with rotation baked into TEXCOORD_" + std::to_string(info.texCoord));
  }
  if (map.blur > 0.0f) diag_.info(where, channel + " map blur " + std::to_string(map.blur) + " has no glTF equivalent");
  return info.index;
}

void Builder::addMaterial(size_t i) {
  const Material& m = scene_.materials[i];
  current_material_ = i;
  const std::string where = "material '" + m.name + "'";
  const PbrApprox p = pbrApproximation(m);
  tinygltf::Material g;
  g.name = utf8(m.name);
  auto& pbr = g.pbrMetallicRoughness;
  pbr.baseColorFactor = {static_cast<double>(p.base_color[0]), static_cast<double>(p.base_color[1]), static_cast<double>(p.base_color[2]), static_cast<double>(p.base_color[3])};
  pbr.metallicFactor = 0.0;
  pbr.roughnessFactor = static_cast<double>(p.roughness);
  bool has_tex = false;

  if (const auto& d = m.map(MapChannel::Diffuse)) {
    if (addTexture(*d, where, "diffuse", pbr.baseColorTexture) >= 0) {
      has_tex = true;
      // 3ds Max: diffuse = lerp(colour, texel, amount); glTF: texel × factor. At amount 1 the
      // texel replaces the colour, so the factor is white (× 1 − si for mono self-illum).
      const float dim = m.self_illum_color ? 1.0f : 1.0f - clamp01(m.self_illum);
      pbr.baseColorFactor[0] = pbr.baseColorFactor[1] = pbr.baseColorFactor[2] = static_cast<double>(dim);
      if (d->amount < 0.999f)
        diag_.warn(where, "diffuse map amount " + std::to_string(d->amount) +
                              " < 1 cannot be expressed in glTF (texture × factor); texture used at full strength");
    }
  }
  g.alphaMode = p.blend ? "BLEND" : "OPAQUE";
  g.doubleSided = m.two_sided;
  g.emissiveFactor = {static_cast<double>(p.emissive[0]), static_cast<double>(p.emissive[1]), static_cast<double>(p.emissive[2])};
  if (const auto& si = m.map(MapChannel::SelfIllum)) {
    tinygltf::TextureInfo ti;
    if (addTexture(*si, where, "self-illumination", ti) >= 0) {
      has_tex = true;
      g.emissiveTexture = ti;
      for (int k = 0; k < 3; ++k) g.emissiveFactor[static_cast<size_t>(k)] = static_cast<double>(lin(clamp01(m.diffuse[k])));
      diag_.warn(where, "self-illumination map approximated as emissiveTexture × diffuse colour");
    }
  }

  // KHR_materials_specular (approximate).
  {
    tinygltf::Value::Object spec;
    spec["specularFactor"] = tinygltf::Value(static_cast<double>(p.specular_factor));
    spec["specularColorFactor"] = numArray({static_cast<double>(p.specular_color[0]), static_cast<double>(p.specular_color[1]), static_cast<double>(p.specular_color[2])});
    if (const auto& sm = m.map(MapChannel::Specular)) {
      tinygltf::TextureInfo ti;
      if (addTexture(*sm, where, "specular", ti) >= 0) {
        has_tex = true;
        tinygltf::Value::Object t;
        t["index"] = tinygltf::Value(ti.index);
        if (ti.texCoord != 0) t["texCoord"] = tinygltf::Value(ti.texCoord);
        if (!ti.extensions.empty()) {
          tinygltf::Value::Object e;
          for (auto& [k, v] : ti.extensions) e[k] = v;
          t["extensions"] = tinygltf::Value(std::move(e));
        }
        spec["specularColorTexture"] = tinygltf::Value(std::move(t));
      }
    }
    g.extensions["KHR_materials_specular"] = tinygltf::Value(std::move(spec));
    ext_used_.insert("KHR_materials_specular");
  }

  // Lossy steps, one line each.
  if (m.ambient != m.diffuse)
    diag_.warn(where, "ambient colour differs from diffuse and has no glTF equivalent (kept in extras.phong)");
  if (m.specular_level > 1.0f)
    diag_.warn(where, "specular level " + std::to_string(m.specular_level) + " > 1 clamped to specularFactor 1");
  if (m.soften > 0.0f && m.specular_level > 0.0f) diag_.info(where, "soften has no glTF equivalent (kept in extras.phong)");
  if (m.map(MapChannel::Bump)) diag_.warn(where, "bump map is a height map; glTF needs a normal map: left out");
  if (m.map(MapChannel::Reflection)) diag_.warn(where, "reflection map has no glTF equivalent: left out");
  if (m.map(MapChannel::Opacity)) diag_.warn(where, "opacity map would need baking into the base colour alpha: left out");
  if (m.map(MapChannel::SpecularLevel)) diag_.warn(where, "specular-level map has no exact glTF equivalent: left out");
  if (m.map(MapChannel::Glossiness)) diag_.warn(where, "glossiness map has no exact glTF equivalent: left out");
  if (m.map(MapChannel::Texture2)) diag_.warn(where, "second texture map (TEX2MAP) has no glTF equivalent: left out");
  if (m.wire) diag_.info(where, "wireframe material written as a solid surface");

  // Exact Phong material.
  json phong = materialToJson(m);
  if (i < source_.size() && source_[i].is_object()) phong["source_3ds"] = source_[i];
  // Added to the JSON document after tinygltf has serialised the model (run()).
  json extras = json::object();
  if (asTinygltfWritesIt(phong)) extras["phong"] = std::move(phong);
  else extras = nullptr;
  material_extras_.push_back(std::move(extras));
  model_.materials.push_back(std::move(g));
  mat_has_texture_.push_back(has_tex);
}

void Builder::addMesh(size_t mi) {
  const TriMesh& tm = scene_.meshes[mi];
  const size_t nv = tm.positions.size();
  if (nv == 0 || tm.indices.empty()) return;
  const bool zup = scene_.up_axis == UpAxis::Z;
  // Attributes are converted from the scene into the staging block as each view is written
  // (addView): the scene's arrays outlive the Builder, so the fills may run again for .glb.
  auto emit3 = [&](const std::vector<glm::vec3>& src) -> int {
    const glm::vec3* s = src.data();
    const uint8_t* bytes = nullptr;
    size_t view = addView(
        nv * 12, TINYGLTF_TARGET_ARRAY_BUFFER, nullptr,
        [s, nv, zup](uint8_t* out) {
          float* dst = reinterpret_cast<float*>(out);
          if (!zup) {
            static_assert(sizeof(glm::vec3) == 12, "glm::vec3 is three packed floats");
            std::memcpy(dst, s, nv * 12);
            return;
          }
          for (size_t v = 0; v < nv; ++v) {
            const glm::vec3& a = s[v];
            dst[v * 3] = a.x;
            dst[v * 3 + 1] = a.z;
            dst[v * 3 + 2] = -a.y + 0.0f;
          }
        },
        true, &bytes);
    return addAccessorVec(view, TINYGLTF_TYPE_VEC3, nv, reinterpret_cast<const float*>(bytes), 3);
  };
  bool need_uv = !tm.uvs.empty();
  bool zero_uv = false;
  if (!need_uv) {
    for (const auto& pr : tm.primitives)
      if (pr.material >= 0 && static_cast<size_t>(pr.material) < mat_has_texture_.size() &&
          mat_has_texture_[static_cast<size_t>(pr.material)])
        need_uv = zero_uv = true;
  }
  if (zero_uv)
    diag_.warn("mesh '" + tm.name + "'", "textured material on a mesh without texture coordinates: UVs set to 0");
  // TEXCOORD_0 in glTF's convention: V up (3ds) → V down (glTF); all 0 without source UVs.
  const glm::vec2* src_uv = zero_uv ? nullptr : tm.uvs.data();
  auto uv_fill = [src_uv, nv](uint8_t* out) {
    float* dst = reinterpret_cast<float*>(out);
    if (!src_uv) {
      std::fill(dst, dst + nv * 2, 0.0f);
      return;
    }
    for (size_t v = 0; v < nv; ++v) {
      dst[v * 2] = src_uv[v].x;
      dst[v * 2 + 1] = 1.0f - src_uv[v].y;
    }
  };

  tinygltf::Mesh mesh;
  mesh.name = utf8(tm.name);
  const int pa = emit3(tm.positions);
  const int na = emit3(tm.normals);
  int ua = -1;
  if (need_uv) {
    const uint8_t* bytes = nullptr;
    size_t view = addView(nv * 8, TINYGLTF_TARGET_ARRAY_BUFFER, nullptr, uv_fill, true, &bytes);
    ua = addAccessorVec(view, TINYGLTF_TYPE_VEC2, nv, reinterpret_cast<const float*>(bytes), 2);
  }
  const bool small = nv <= 65535;
  size_t iview;
  if (small) {
    const uint32_t* s = tm.indices.data();
    const size_t ni = tm.indices.size();
    iview = addView(ni * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, nullptr, [s, ni](uint8_t* out) {
      uint16_t* dst = reinterpret_cast<uint16_t*>(out);
      for (size_t k = 0; k < ni; ++k) dst[k] = static_cast<uint16_t>(s[k]);
    });
  } else {
    iview = addView(tm.indices.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
                    reinterpret_cast<const uint8_t*>(tm.indices.data()), nullptr);
  }
  for (const TriMesh::Primitive& pr : tm.primitives) {
    if (pr.index_count == 0) continue;
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(iview);
    a.byteOffset = static_cast<size_t>(pr.first_index) * (small ? 2 : 4);
    a.componentType = small ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.count = pr.index_count;
    a.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(a);
    tinygltf::Primitive p;
    p.indices = static_cast<int>(model_.accessors.size() - 1);
    p.attributes["POSITION"] = pa;
    p.attributes["NORMAL"] = na;
    if (ua >= 0) p.attributes["TEXCOORD_0"] = ua;
    p.material = pr.material;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    if (auto bk = bakes_.find(static_cast<size_t>(pr.material)); pr.material >= 0 && bk != bakes_.end()) {
      for (size_t k = 0; k < bk->second.size(); ++k) {
        const std::string attr = "TEXCOORD_" + std::to_string(k + 1);
        const std::string key = std::to_string(mi) + "/" + std::to_string(pr.material) + "/" + attr;
        auto cached = baked_accessor_.find(key);
        if (cached == baked_accessor_.end()) {
          // TEXCOORD_0 (glTF convention) through the baked affine; 0 without source UVs.
          const UvAffine aff = bk->second[k];
          const glm::vec2* suv = tm.uvs.empty() ? nullptr : tm.uvs.data();
          const uint8_t* bytes = nullptr;
          size_t view = addView(
              nv * 8, TINYGLTF_TARGET_ARRAY_BUFFER, nullptr,
              [aff, suv, nv](uint8_t* out) {
                float* dst = reinterpret_cast<float*>(out);
                for (size_t v = 0; v < nv; ++v) {
                  if (!suv) {
                    dst[v * 2] = dst[v * 2 + 1] = 0.0f;
                    continue;
                  }
                  const float u0 = suv[v].x, v0 = 1.0f - suv[v].y;
                  glm::dvec2 t = aff.apply(glm::dvec2(u0, v0));
                  dst[v * 2] = static_cast<float>(t.x);
                  dst[v * 2 + 1] = static_cast<float>(t.y);
                }
              },
              true, &bytes);
          int acc = addAccessorVec(view, TINYGLTF_TYPE_VEC2, nv, reinterpret_cast<const float*>(bytes), 2);
          cached = baked_accessor_.emplace(key, acc).first;
        }
        p.attributes[attr] = cached->second;
      }
    }
    mesh.primitives.push_back(p);
    ++result_.stats.primitives;
    result_.stats.triangles += pr.index_count / 3;
  }
  if (mesh.primitives.empty()) return;
  result_.stats.vertices += nv;
  ++result_.stats.meshes;
  model_.meshes.push_back(std::move(mesh));
  tinygltf::Node node;
  node.name = utf8(tm.name);
  node.mesh = static_cast<int>(model_.meshes.size() - 1);
  model_.nodes.push_back(node);
}

void Builder::addCamera() {
  if (!scene_.has_camera) return;
  const bool zup = scene_.up_axis == UpAxis::Z;
  auto conv = [&](glm::vec3 p) { return zup ? glm::dvec3(p.x, p.z, -p.y) : glm::dvec3(p); };
  glm::dvec3 eye = conv(scene_.camera.eye), target = conv(scene_.camera.target), up = conv(scene_.camera.up);
  glm::dvec3 f = target - eye;
  if (!(glm::length(f) > 0.0)) return;
  f = glm::normalize(f);
  glm::dvec3 r = glm::cross(f, up);
  if (!(glm::length(r) > 1e-9)) return;
  r = glm::normalize(r);
  glm::dvec3 u = glm::cross(r, f);
  // Camera looks down −Z with +Y up: columns (r, u, −f). Rotation matrix → quaternion.
  const double m00 = r.x, m01 = u.x, m02 = -f.x, m10 = r.y, m11 = u.y, m12 = -f.y, m20 = r.z, m21 = u.z, m22 = -f.z;
  double qw, qx, qy, qz;
  double tr = m00 + m11 + m22;
  if (tr > 0) {
    double s = std::sqrt(tr + 1.0) * 2;
    qw = 0.25 * s, qx = (m21 - m12) / s, qy = (m02 - m20) / s, qz = (m10 - m01) / s;
  } else if (m00 > m11 && m00 > m22) {
    double s = std::sqrt(1.0 + m00 - m11 - m22) * 2;
    qw = (m21 - m12) / s, qx = 0.25 * s, qy = (m01 + m10) / s, qz = (m02 + m20) / s;
  } else if (m11 > m22) {
    double s = std::sqrt(1.0 + m11 - m00 - m22) * 2;
    qw = (m02 - m20) / s, qx = (m01 + m10) / s, qy = 0.25 * s, qz = (m12 + m21) / s;
  } else {
    double s = std::sqrt(1.0 + m22 - m00 - m11) * 2;
    qw = (m10 - m01) / s, qx = (m02 + m20) / s, qy = (m12 + m21) / s, qz = 0.25 * s;
  }
  double ql = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
  tinygltf::Camera cam;
  cam.type = "perspective";
  double fov = static_cast<double>(scene_.camera.fov_deg);
  if (!(fov > 0.0 && fov < 180.0)) fov = 35.0;
  cam.perspective.yfov = fov * 3.14159265358979323846 / 180.0;
  // tinygltf 2.7 always writes zfar (0 = "infinite" is out of range for the validator): use
  // twice the distance from the eye to the farthest vertex, znear = zfar / 10⁴.
  double far = 0.0;
  for (const TriMesh& tm : scene_.meshes)
    for (const glm::vec3& p : tm.positions) far = std::max(far, glm::length(glm::dvec3(p) - glm::dvec3(scene_.camera.eye)));
  cam.perspective.zfar = far > 0.0 && std::isfinite(far) ? 2.0 * far : 1000.0;
  cam.perspective.znear = cam.perspective.zfar * 1e-4;
  cam.perspective.aspectRatio = static_cast<double>(scene_.image.width) / std::max(1, scene_.image.height);
  model_.cameras.push_back(cam);
  tinygltf::Node node;
  node.name = "camera";
  node.camera = static_cast<int>(model_.cameras.size() - 1);
  node.translation = {eye.x, eye.y, eye.z};
  node.rotation = {qx / ql, qy / ql, qz / ql, qw / ql};
  model_.nodes.push_back(node);
}

GltfWriteResult Builder::run() {
  result_.ok = true;
  model_.asset.version = "2.0";
  model_.asset.generator = "phong3ds 3ds2gltf";
  for (size_t i = 0; i < scene_.materials.size(); ++i) addMaterial(i);
  for (size_t i = 0; i < scene_.meshes.size(); ++i) addMesh(i);
  addCamera();
  if (!scene_.lights.empty())
    diag_.info("", std::to_string(scene_.lights.size()) + " light(s) not written (the glTF carries no lights)");
  if (!model_.nodes.empty()) {
    tinygltf::Scene sc;
    for (size_t i = 0; i < model_.nodes.size(); ++i) sc.nodes.push_back(static_cast<int>(i));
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
    return fail(kExitWriteFailed, out_.string() + ": the glTF JSON could not be written: " + e.what()), result_;
  }
  std::string head;  // .glb: header + JSON chunk header (+ JSON, padded) ... BIN chunk header
  if (opt_.binary) {
    while (text.size() % 4) text.push_back(' ');
    auto u32 = [](std::string& o, uint32_t v) {
      for (int k = 0; k < 4; ++k) o.push_back(static_cast<char>((v >> (8 * k)) & 0xFF));
    };
    const uint64_t total = 12 + 8 + text.size() + (bin_bytes == 0 ? 0 : 8 + bin_bytes);
    if (total > UINT32_MAX) return fail(kExitWriteFailed, out_.string() + ": more than 4 GiB, too big for .glb"), result_;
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
  if (!main_file.ok() || !main_file.write(text) || (opt_.binary && bin_bytes > 0 && !writeGlbViews(main_file)))
    return fail(kExitWriteFailed, out_.string() + ": " + main_file.error()), result_;
  result_.stats.bytes += text.size() + (opt_.binary ? bin_bytes : 0);
  // Commit: images, then .bin, then the .gltf/.glb that refers to them.
  for (auto& p : pending_)
    if (!p.file->commit()) return fail(kExitWriteFailed, p.file->destination().string() + ": " + p.file->error()), result_;
  if (bin_file_ && !bin_file_->commit()) return fail(kExitWriteFailed, bin_path.string() + ": " + bin_file_->error()), result_;
  if (!main_file.commit()) return fail(kExitWriteFailed, out_.string() + ": " + main_file.error()), result_;
  result_.stats.materials = model_.materials.size();
  return result_;
}

// Image loader for reading back: keep nothing, decode nothing (we only want extras).
bool noImageLoad(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

}  // namespace

GltfWriteResult writeGltf(const Scene& scene, const std::vector<json>& source_3ds, const fs::path& out,
                          const GltfOptions& options, Diagnostics& diag) {
  Builder b(scene, source_3ds, out, options, diag);
  return b.run();
}

bool readGltfPhongMaterials(const fs::path& file, std::vector<Material>& out, std::string& error) {
  tinygltf::TinyGLTF tg;
  tg.SetImageLoader(noImageLoad, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  std::vector<uint8_t> bytes;
  if (!readFile(file, bytes, error)) return false;
  bool ok;
  const std::string base = file.parent_path().string();
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0)
    ok = tg.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), base);
  else
    ok = tg.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                static_cast<unsigned>(bytes.size()), base);
  if (!ok) {
    error = file.string() + ": " + err;
    return false;
  }
  out.clear();
  for (const tinygltf::Material& m : model.materials) {
    if (!m.extras.Has("phong")) {
      error = file.string() + ": material '" + m.name + "' has no extras.phong";
      return false;
    }
    json j = fromValue(m.extras.Get("phong"));
    Diagnostics d(file.string());
    out.push_back(materialFromJson(j, d, "materials[" + std::to_string(out.size()) + "].extras.phong"));
    if (d.hasErrors()) {
      error = d.items().front().str();
      return false;
    }
  }
  return true;
}

}  // namespace p3ds
