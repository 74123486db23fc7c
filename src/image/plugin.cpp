// Everything that goes through the OpenImageIO plugin (oiio_plugin.cpp, its C ABI in
// oiio_plugin_abi.h): loading it with dlopen() on first use, EXR files, texture reading, stored
// pixels in any format, text. A program that never calls these never loads OpenImageIO.
#include <dlfcn.h>

#include <cmath>
#include <cstring>
#include <mutex>

#include "core/atomic_file.h"
#include "core/companion.h"
#include "image/image.h"
#include "image/oiio_plugin_abi.h"

namespace p3ds {

namespace {

struct Plugin {
  bool loaded = false;
  std::string status;  // path loaded from, or why not
  p3ds_oiio_write_exr_fn write_exr = nullptr;
  p3ds_oiio_read_fn read = nullptr;
  p3ds_oiio_free_fn free_fn = nullptr;
  p3ds_oiio_free_strings_fn free_strings = nullptr;
  p3ds_oiio_text_fn text = nullptr;
  p3ds_oiio_read_stored_fn read_stored = nullptr;
  p3ds_oiio_write_stored_fn write_stored = nullptr;
};

Plugin g_plugin;
std::once_flag g_plugin_once;
constexpr const char* kPluginFile = "libp3ds_oiio_plugin.so";

// P3DS_PLUGIN_REL_DIR (the plugin relative to the installed executables) and
// P3DS_PLUGIN_BUILD_DIR (where the build puts it) come from src/image/CMakeLists.txt.
void loadPlugin() {
  const std::vector<std::filesystem::path> candidates =
      companionCandidates("P3DS_OIIO_PLUGIN", kPluginFile, P3DS_PLUGIN_REL_DIR, P3DS_PLUGIN_BUILD_DIR);
  std::string tried;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (!std::filesystem::exists(c, ec)) {
      tried += (tried.empty() ? "" : ", ") + c.string();
      continue;
    }
    void* h = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      g_plugin.status = "cannot load " + c.string() + ": " + (e ? e : "dlopen failed");
      return;
    }
    auto abi = reinterpret_cast<p3ds_oiio_abi_fn>(dlsym(h, "p3ds_oiio_abi"));
    if (!abi || abi() != P3DS_OIIO_PLUGIN_ABI) {
      g_plugin.status = c.string() + " is not a compatible phong3ds OpenImageIO plugin";
      return;
    }
    g_plugin.write_exr = reinterpret_cast<p3ds_oiio_write_exr_fn>(dlsym(h, "p3ds_oiio_write_exr"));
    g_plugin.read = reinterpret_cast<p3ds_oiio_read_fn>(dlsym(h, "p3ds_oiio_read"));
    g_plugin.free_fn = reinterpret_cast<p3ds_oiio_free_fn>(dlsym(h, "p3ds_oiio_free"));
    g_plugin.free_strings = reinterpret_cast<p3ds_oiio_free_strings_fn>(dlsym(h, "p3ds_oiio_free_strings"));
    g_plugin.text = reinterpret_cast<p3ds_oiio_text_fn>(dlsym(h, "p3ds_oiio_text"));
    g_plugin.read_stored = reinterpret_cast<p3ds_oiio_read_stored_fn>(dlsym(h, "p3ds_oiio_read_stored"));
    g_plugin.write_stored = reinterpret_cast<p3ds_oiio_write_stored_fn>(dlsym(h, "p3ds_oiio_write_stored"));
    if (!g_plugin.write_exr || !g_plugin.read || !g_plugin.free_fn || !g_plugin.free_strings ||
        !g_plugin.text || !g_plugin.read_stored || !g_plugin.write_stored) {
      g_plugin.status = c.string() + " lacks an entry point";
      return;
    }
    g_plugin.loaded = true;
    g_plugin.status = c.string();
    return;  // the handle stays open for the life of the process
  }
  g_plugin.status = "OpenImageIO plugin " + std::string(kPluginFile) + " not found (looked in " + tried +
                    "; set P3DS_OIIO_PLUGIN to its path)";
}

const Plugin& plugin() {
  std::call_once(g_plugin_once, loadPlugin);
  return g_plugin;
}

}  // namespace

bool oiioPluginLoaded() { return g_plugin.loaded; }  // never triggers a load
std::string oiioPluginStatus() { return plugin().status; }

std::string writeExr(const std::filesystem::path& path, const ImageF& image, const ImageMetadata& meta,
                     const std::vector<std::filesystem::path>& inputs) {
  if (image.empty()) return "empty image";
  const Plugin& p = plugin();
  if (!p.loaded) return p.status;
  std::vector<float> clean(image.rgb);
  for (float& v : clean)
    if (!std::isfinite(v)) v = 0.0f;
  std::vector<const char*> keys, values;
  for (const auto& [k, v] : meta) {
    keys.push_back(k.c_str());
    values.push_back(v.c_str());
  }
  AtomicFile file(path, inputs);
  if (!file.ok()) return file.error();
  char err[512] = {0};
  if (p.write_exr(file.tempPath().c_str(), image.width, image.height, clean.data(),
                  static_cast<int>(keys.size()), keys.data(), values.data(), err, sizeof err) != 0)
    return std::string("EXR writing failed: ") + err;
  if (!file.commit())
    return file.error().empty() ? std::string("cannot write ") + path.string() : file.error();
  return {};
}

namespace {
std::string readThroughPlugin(const std::filesystem::path& path, ImageF& out, ImageMetadata* meta) {
  const Plugin& p = plugin();
  if (!p.loaded) return p.status;
  int w = 0, h = 0, n = 0;
  float* rgb = nullptr;
  char** keys = nullptr;
  char** values = nullptr;
  char err[512] = {0};
  if (p.read(path.c_str(), &w, &h, &rgb, meta ? &n : nullptr, meta ? &keys : nullptr,
             meta ? &values : nullptr, err, sizeof err) != 0)
    return err;
  out = ImageF(w, h);
  std::memcpy(out.rgb.data(), rgb, out.rgb.size() * sizeof(float));
  p.free_fn(rgb);
  if (meta) {
    meta->clear();
    for (int i = 0; i < n; ++i) meta->emplace_back(keys[i], values[i]);
    p.free_strings(keys, n);
    p.free_strings(values, n);
  }
  return {};
}
}  // namespace

std::string readExr(const std::filesystem::path& path, ImageF& out, ImageMetadata* meta) {
  return readThroughPlugin(path, out, meta);
}

std::string readImage(const std::filesystem::path& path, ImageF& out) {
  return readThroughPlugin(path, out, nullptr);
}

// ------------------------------------------------------------------------- stored pixels

std::string readStoredImage(const std::filesystem::path& path, StoredImage& out) {
  const Plugin& p = plugin();
  if (!p.loaded) return p.status;
  int w = 0, h = 0, ch = 0, bits = 0, frames = 0;
  char format[64] = {0};
  void* pixels = nullptr;
  char err[512] = {0};
  if (p.read_stored(path.c_str(), &w, &h, &ch, &bits, &frames, format, sizeof format, &pixels, err,
                    sizeof err) != 0)
    return err;
  out = StoredImage{};
  out.width = w;
  out.height = h;
  out.channels = ch;
  out.bits = bits;
  out.frames = frames;
  out.format = format;
  const auto* b = static_cast<const uint8_t*>(pixels);
  out.data.assign(b, b + out.sampleCount() * static_cast<size_t>(bits / 8));
  p.free_fn(pixels);
  return {};
}

std::string writeStoredImage(const std::filesystem::path& path, const std::vector<StoredImage>& frames) {
  if (frames.empty()) return "no frames";
  const StoredImage& f0 = frames.front();
  for (const StoredImage& f : frames)
    if (f.width != f0.width || f.height != f0.height || f.channels != f0.channels || f.bits != f0.bits ||
        f.data.size() != f0.sampleCount() * static_cast<size_t>(f0.bits / 8))
      return "frames differ in size or layout";
  const Plugin& p = plugin();
  if (!p.loaded) return p.status;
  std::vector<const void*> ptrs;
  for (const StoredImage& f : frames) ptrs.push_back(f.data.data());
  char err[512] = {0};
  if (p.write_stored(path.c_str(), f0.width, f0.height, f0.channels, f0.bits, static_cast<int>(ptrs.size()),
                     ptrs.data(), err, sizeof err) != 0)
    return err;
  return {};
}

std::string drawText(ImageF& image, int x, int y, const std::string& text, int font_size, glm::vec3 color) {
  if (image.empty()) return "empty image";
  const Plugin& p = plugin();
  if (!p.loaded) return p.status;
  const float c[3] = {color.x, color.y, color.z};
  char err[512] = {0};
  if (p.text(image.rgb.data(), image.width, image.height, x, y, text.c_str(), font_size, c, err,
             sizeof err) != 0)
    return std::string("text rendering failed: ") + err;
  return {};
}

}  // namespace p3ds
