// Image I/O. PNG through libpng directly (lean start-up); EXR, texture reading and text through
// the OpenImageIO plugin (oiio_plugin.cpp), dlopen()ed on first use.
// PNG encoding follows the libpng manual (libpng.txt, "Writing"): custom write function into a
// memory buffer, tEXt chunks via png_set_text, setjmp error handling.
#include "image/image.h"

#include <dlfcn.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "core/atomic_file.h"
#include "image/oiio_plugin_abi.h"

namespace p3ds {

ImageF::ImageF(int w, int h, glm::vec3 fill) : width(w), height(h) {
  const size_t n = static_cast<size_t>(std::max(w, 0)) * static_cast<size_t>(std::max(h, 0));
  rgb.resize(n * 3);
  for (size_t i = 0; i < n; ++i) {
    rgb[i * 3 + 0] = fill.x;
    rgb[i * 3 + 1] = fill.y;
    rgb[i * 3 + 2] = fill.z;
  }
}

uint8_t toByte(float v) {
  if (!(v > 0.0f)) return 0;  // also NaN
  if (v >= 1.0f) return 255;
  // lround(x) for 0 < x < 255, without the libm call (2 ms of a 256² swatch): x + 0.5 is exact in
  // double and truncation is floor for positive values, so halves round up as lround does.
  // (In float, x + 0.5 can round up to the next integer: x = 0.5 − 2⁻²⁵ would give 1, not 0.)
  return static_cast<uint8_t>(static_cast<double>(v * 255.0f) + 0.5);
}

void toBytes(const float* __restrict in, uint8_t* __restrict out, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const float v = in[i];
    const float c = v > 0.0f ? std::min(v, 1.0f) : 0.0f;  // [0, 1]; NaN → 0
    // c = 1 gives 255.5 → 255; otherwise toByte's rounding.
    out[i] = static_cast<uint8_t>(static_cast<int32_t>(static_cast<double>(c * 255.0f) + 0.5));
  }
}

ImageFormat imageFormatFor(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".exr") return ImageFormat::Exr;
  return ImageFormat::Unknown;
}

// ---------------------------------------------------------------------------------------- PNG

namespace {

struct PngErr {
  std::string message;
};

void pngError(png_structp png, png_const_charp msg) {
  auto* e = static_cast<PngErr*>(png_get_error_ptr(png));
  if (e) e->message = msg ? msg : "libpng error";
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

void pngWriteData(png_structp png, png_bytep data, png_size_t len) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + len);
}
void pngFlush(png_structp) {}

struct ReadCursor {
  const std::vector<uint8_t>* bytes;
  size_t pos;
};
void pngReadData(png_structp png, png_bytep data, png_size_t len) {
  auto* c = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (c->pos + len > c->bytes->size()) png_error(png, "truncated PNG");
  std::memcpy(data, c->bytes->data() + c->pos, len);
  c->pos += len;
}

// Everything libpng may longjmp out of lives in these two functions, which own no C++ objects.
bool encodeRows(std::vector<png_bytep>& rows, int w, int h, std::vector<png_text>& texts, int level,
                std::vector<uint8_t>* out, PngErr* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, pngWriteData, pngFlush);
  png_set_compression_level(png, level);
  // One filter for every row instead of libpng's per-row trial of all five: faster, and for
  // renders smaller too (a 256² swatch at level 1: 21.6 KB with Up, 28.4 KB adaptive).
  png_set_filter(png, 0, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(w), static_cast<png_uint_32>(h), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!texts.empty()) png_set_text(png, info, texts.data(), static_cast<int>(texts.size()));
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct Decoded {
  png_uint_32 w = 0, h = 0;
  std::vector<uint8_t> pixels;  // RGB8
  std::vector<std::pair<std::string, std::string>> texts;
};

bool decodeRows(ReadCursor* cursor, Decoded* d, PngErr* err) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, err, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, cursor, pngReadData);
  png_set_user_limits(png, 1u << 15, 1u << 15);
  png_read_info(png, info);
  png_uint_32 w = 0, h = 0;
  int depth = 0, color = 0;
  png_get_IHDR(png, info, &w, &h, &depth, &color, nullptr, nullptr, nullptr);
  // Refuse before allocating: a few bytes of IHDR can claim gigabytes of pixels.
  if (static_cast<long long>(w) * h > P3DS_MAX_READ_PIXELS) {
    err->message = "image of " + std::to_string(w) + " x " + std::to_string(h) +
                   " pixels is larger than the limit of 2^26 pixels";
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (depth == 16) png_set_strip_16(png);
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (color & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_strip_alpha(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<size_t>(w) * 3) png_error(png, "unsupported PNG layout");
  d->w = w;
  d->h = h;
  d->pixels.resize(static_cast<size_t>(w) * h * 3);
  for (png_uint_32 y = 0; y < h; ++y)
    png_read_row(png, d->pixels.data() + static_cast<size_t>(y) * w * 3, nullptr);
  png_read_end(png, info);
  png_textp text = nullptr;
  int n = 0;
  png_get_text(png, info, &text, &n);
  for (int i = 0; i < n; ++i) d->texts.emplace_back(text[i].key, text[i].text ? text[i].text : "");
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

std::string encodePng(const ImageF& image, const ImageMetadata& meta, std::vector<uint8_t>& out,
                      int compression) {
  if (image.empty()) return "empty image";
  const size_t w = static_cast<size_t>(image.width), h = static_cast<size_t>(image.height);
  std::vector<uint8_t> pixels(w * h * 3);
  toBytes(image.rgb.data(), pixels.data(), pixels.size());
  std::vector<png_bytep> rows(h);
  for (size_t y = 0; y < h; ++y) rows[y] = pixels.data() + y * w * 3;
  // PNG keywords are 1–79 Latin-1 characters; ours are ASCII.
  std::vector<std::string> keys, values;
  for (const auto& [k, v] : meta) {
    keys.push_back(k.substr(0, 79));
    values.push_back(v);
  }
  std::vector<png_text> texts(meta.size());
  for (size_t i = 0; i < texts.size(); ++i) {
    texts[i] = png_text{};
    texts[i].compression = PNG_TEXT_COMPRESSION_NONE;
    texts[i].key = keys[i].data();
    texts[i].text = values[i].data();
    texts[i].text_length = values[i].size();
  }
  out.clear();
  out.reserve(w * h);
  PngErr err;
  if (!encodeRows(rows, image.width, image.height, texts, std::clamp(compression, 0, 9), &out, &err))
    return "PNG encoding failed: " + (err.message.empty() ? std::string("libpng error") : err.message);
  return {};
}

std::string decodePng(const std::vector<uint8_t>& bytes, ImageF& out, ImageMetadata* meta) {
  ReadCursor cursor{&bytes, 0};
  Decoded d;
  PngErr err;
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) return "not a PNG file";
  if (!decodeRows(&cursor, &d, &err)) return "PNG decoding failed: " + err.message;
  out = ImageF(static_cast<int>(d.w), static_cast<int>(d.h));
  for (size_t i = 0; i < d.pixels.size(); ++i) out.rgb[i] = static_cast<float>(d.pixels[i]) / 255.0f;
  if (meta) *meta = d.texts;
  return {};
}

std::string writePng(const std::filesystem::path& path, const ImageF& image, const ImageMetadata& meta,
                     const std::vector<std::filesystem::path>& inputs, int compression) {
  std::vector<uint8_t> bytes;
  std::string e = encodePng(image, meta, bytes, compression);
  if (!e.empty()) return e;
  return writeFileAtomic(path, bytes, inputs);
}

// ----------------------------------------------------------------------------- plugin loading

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

std::filesystem::path exeDir() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path();
}

void loadPlugin() {
  std::vector<std::filesystem::path> candidates;
  // An explicit P3DS_OIIO_PLUGIN is the only place looked at.
  const char* env = std::getenv("P3DS_OIIO_PLUGIN");
  if (env && *env) candidates.emplace_back(env);
  const auto dir = env && *env ? std::filesystem::path() : exeDir();
  if (!dir.empty()) {
#ifdef P3DS_PLUGIN_REL_DIR
    candidates.push_back(dir / P3DS_PLUGIN_REL_DIR / kPluginFile);
#endif
    candidates.push_back(dir / "../lib/phong3ds" / kPluginFile);
    candidates.push_back(dir / kPluginFile);
  }
#ifdef P3DS_PLUGIN_BUILD_DIR
  if (!(env && *env)) candidates.push_back(std::filesystem::path(P3DS_PLUGIN_BUILD_DIR) / kPluginFile);
#endif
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

std::string writeImage(const std::filesystem::path& path, const ImageF& image, const ImageMetadata& meta,
                       const std::vector<std::filesystem::path>& inputs) {
  switch (imageFormatFor(path)) {
    case ImageFormat::Png:
      return writePng(path, image, meta, inputs);
    case ImageFormat::Exr:
      return writeExr(path, image, meta, inputs);
    default:
      return "unsupported output format '" + path.extension().string() + "' (use .png or .exr)";
  }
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

namespace {

int pngColorType(int channels) {
  switch (channels) {
    case 1:
      return PNG_COLOR_TYPE_GRAY;
    case 2:
      return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3:
      return PNG_COLOR_TYPE_RGB;
    default:
      return PNG_COLOR_TYPE_RGB_ALPHA;
  }
}

bool encodeStoredRows(std::vector<png_bytep>& rows, const StoredImage& im, std::vector<uint8_t>* out,
                      PngErr* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, pngWriteData, pngFlush);
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, static_cast<png_uint_32>(im.width), static_cast<png_uint_32>(im.height), im.bits,
               pngColorType(im.channels), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, rows.data());
  // PNG stores 16-bit samples big-endian; ours are in the machine's order.
  const uint16_t one = 1;
  const bool little = *reinterpret_cast<const uint8_t*>(&one) == 1;
  png_write_png(png, info, im.bits == 16 && little ? PNG_TRANSFORM_SWAP_ENDIAN : PNG_TRANSFORM_IDENTITY,
                nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool decodeStoredRows(ReadCursor* cursor, StoredImage* d, PngErr* err) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, err, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, cursor, pngReadData);
  png_set_user_limits(png, 1u << 15, 1u << 15);
  png_read_info(png, info);
  png_uint_32 w = 0, h = 0;
  int depth = 0, color = 0;
  png_get_IHDR(png, info, &w, &h, &depth, &color, nullptr, nullptr, nullptr);
  if (static_cast<long long>(w) * h > P3DS_MAX_READ_PIXELS) {
    err->message = "image of " + std::to_string(w) + " x " + std::to_string(h) +
                   " pixels is larger than the limit of 2^26 pixels";
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (depth < 8) png_set_packing(png);
  if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  const uint16_t one = 1;
  if (depth == 16 && *reinterpret_cast<const uint8_t*>(&one) == 1) png_set_swap(png);
  png_read_update_info(png, info);
  d->width = static_cast<int>(w);
  d->height = static_cast<int>(h);
  d->channels = png_get_channels(png, info);
  d->bits = png_get_bit_depth(png, info);
  const size_t row = png_get_rowbytes(png, info);
  if (row != static_cast<size_t>(w) * static_cast<size_t>(d->channels) * static_cast<size_t>(d->bits / 8))
    png_error(png, "unsupported PNG layout");
  d->data.resize(row * h);
  for (png_uint_32 y = 0; y < h; ++y)
    png_read_row(png, d->data.data() + static_cast<size_t>(y) * row, nullptr);
  png_read_end(png, info);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

std::string encodeStoredPng(const StoredImage& image, std::vector<uint8_t>& out) {
  if (image.width <= 0 || image.height <= 0) return "empty image";
  if (image.channels < 1 || image.channels > 4 || (image.bits != 8 && image.bits != 16) ||
      image.data.size() != image.sampleCount() * static_cast<size_t>(image.bits / 8))
    return "unsupported pixel layout";
  const size_t row = static_cast<size_t>(image.width) * static_cast<size_t>(image.channels) *
                     static_cast<size_t>(image.bits / 8);
  std::vector<png_bytep> rows(static_cast<size_t>(image.height));
  // libpng reads the rows only (png_write_png with no transform that writes into them).
  auto* base = const_cast<uint8_t*>(image.data.data());
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = base + y * row;
  out.clear();
  PngErr err;
  if (!encodeStoredRows(rows, image, &out, &err))
    return "PNG encoding failed: " + (err.message.empty() ? std::string("libpng error") : err.message);
  return {};
}

std::string decodeStoredPng(const std::vector<uint8_t>& bytes, StoredImage& out) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) return "not a PNG file";
  ReadCursor cursor{&bytes, 0};
  PngErr err;
  out = StoredImage{};
  out.format = "png";
  if (!decodeStoredRows(&cursor, &out, &err)) return "PNG decoding failed: " + err.message;
  return {};
}

std::string convertToPng(const std::filesystem::path& path, PngConversion& out) {
  StoredImage im;
  out = PngConversion{};
  if (std::string e = readStoredImage(path, im); !e.empty()) return e;
  // The names users know the formats by (OpenImageIO says "targa", "openexr", ...).
  out.format = im.format == "targa"      ? "TGA"
               : im.format == "openexr"  ? "EXR"
               : im.format == "jpeg2000" ? "JPEG 2000"
                                         : im.format;
  std::transform(out.format.begin(), out.format.end(), out.format.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (im.frames > 1) out.warning = "has " + std::to_string(im.frames) + " frames; the first is used";
  return encodeStoredPng(im, out.png);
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
