// The OpenImageIO plugin: the only file of the project that includes OpenImageIO. Built as a
// separate shared MODULE (libp3ds_oiio_plugin.so) and dlopen()ed by plugin.cpp only when an EXR
// is written or read, a texture is read, or text is drawn — linking OpenImageIO into phong3ds
// would cost ~200 ms at every start (docs/PERFORMANCE.md, "Floors").
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "image/oiio_plugin_abi.h"

namespace {

int fail(char* err, size_t err_len, const std::string& msg) {
  if (err && err_len) {
    std::string one = msg;
    for (char& c : one)
      if (c == '\n' || c == '\r') c = ' ';
    while (!one.empty() && one.back() == ' ') one.pop_back();
    std::strncpy(err, one.c_str(), err_len - 1);
    err[err_len - 1] = '\0';
  }
  return 1;
}

// Why an image is not read ("" when it is): no pixels, or more than P3DS_MAX_READ_PIXELS
// (refused before its pixels are allocated).
std::string refusal(const OIIO::ImageSpec& spec) {
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return "image has no pixels";
  if (static_cast<long long>(spec.width) * spec.height > P3DS_MAX_READ_PIXELS)
    return "image of " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
           " pixels is larger than the limit of 2^26 pixels";
  return {};
}

char* dupString(const std::string& s) {
  char* p = static_cast<char*>(std::malloc(s.size() + 1));
  if (p) std::memcpy(p, s.c_str(), s.size() + 1);
  return p;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int p3ds_oiio_abi(void) { return P3DS_OIIO_PLUGIN_ABI; }

__attribute__((visibility("default"))) int p3ds_oiio_write_exr(const char* path, int w, int h,
                                                               const float* rgb, int n,
                                                               const char* const* keys,
                                                               const char* const* values, char* err,
                                                               size_t err_len) {
  // The destination is a temporary name without an extension (core/atomic_file.h), so the
  // format is chosen by name, not by the path.
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) return fail(err, err_len, "OpenImageIO has no OpenEXR writer: " + OIIO::geterror());
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
  spec.attribute("compression", "zip");
  for (int i = 0; i < n; ++i) spec.attribute(keys[i], values[i]);
  if (!out->open(path, spec)) return fail(err, err_len, out->geterror());
  if (!out->write_image(OIIO::TypeDesc::FLOAT, rgb)) return fail(err, err_len, out->geterror());
  if (!out->close()) return fail(err, err_len, out->geterror());
  return 0;
}

__attribute__((visibility("default"))) int p3ds_oiio_read(const char* path, int* w, int* h, float** rgb,
                                                          int* n, char*** keys, char*** values, char* err,
                                                          size_t err_len) {
  *rgb = nullptr;
  if (n) *n = 0;
  auto in = OIIO::ImageInput::open(path);
  if (!in) return fail(err, err_len, OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (std::string why = refusal(spec); !why.empty()) return fail(err, err_len, why);
  const int nch = spec.nchannels;
  std::vector<float> all(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                         static_cast<size_t>(nch));
  if (!in->read_image(0, 0, 0, nch, OIIO::TypeDesc::FLOAT, all.data()))
    return fail(err, err_len, in->geterror());
  const size_t count = static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height);
  float* dst = static_cast<float*>(std::malloc(count * 3 * sizeof(float)));
  if (!dst) return fail(err, err_len, "out of memory");
  for (size_t i = 0; i < count; ++i) {
    const float* s = &all[i * static_cast<size_t>(nch)];
    // Grey (1 or 2 channels: grey + alpha) is replicated; the alpha channel is dropped.
    const bool grey = nch < 3;
    for (int c = 0; c < 3; ++c) {
      float v = grey ? s[0] : s[c];
      dst[i * 3 + static_cast<size_t>(c)] = std::isfinite(v) ? v : 0.0f;
    }
  }
  *w = spec.width;
  *h = spec.height;
  *rgb = dst;
  if (n && keys && values) {
    std::vector<std::pair<std::string, std::string>> strs;
    for (const auto& p : spec.extra_attribs)
      if (p.type() == OIIO::TypeDesc::STRING) strs.emplace_back(p.name().string(), p.get_string());
    *n = static_cast<int>(strs.size());
    *keys = static_cast<char**>(std::malloc(sizeof(char*) * (strs.size() + 1)));
    *values = static_cast<char**>(std::malloc(sizeof(char*) * (strs.size() + 1)));
    for (size_t i = 0; i < strs.size(); ++i) {
      (*keys)[i] = dupString(strs[i].first);
      (*values)[i] = dupString(strs[i].second);
    }
  }
  return 0;
}

__attribute__((visibility("default"))) int p3ds_oiio_read_stored(const char* path, int* w, int* h,
                                                                 int* channels, int* bits, int* frames,
                                                                 char* format, size_t format_len,
                                                                 void** pixels, char* err, size_t err_len) {
  *pixels = nullptr;
  // Alpha as the file stores it: OpenImageIO otherwise premultiplies TGA, PNG and TIFF alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) return fail(err, err_len, OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  if (std::string why = refusal(spec); !why.empty()) return fail(err, err_len, why);
  // More than 4 channels: RGB, and the alpha channel when it is the fourth.
  const int nch = spec.nchannels <= 4 ? spec.nchannels : (spec.alpha_channel == 3 ? 4 : 3);
  const bool wide = spec.format.size() > 1;
  const OIIO::TypeDesc type = wide ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  const size_t bytes = static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                       static_cast<size_t>(nch) * (wide ? 2 : 1);
  void* dst = std::malloc(bytes);
  if (!dst) return fail(err, err_len, "out of memory");
  if (!in->read_image(0, 0, 0, nch, type, dst)) {
    std::free(dst);
    return fail(err, err_len, in->geterror());
  }
  // OpenImageIO's GIF reader always adds an alpha channel; a GIF stores one only through a
  // transparent palette index, so a frame with no transparent pixel is RGB.
  int kept = nch;
  if (std::strcmp(in->format_name(), "gif") == 0 && nch == 4 && !wide) {
    auto* px = static_cast<uint8_t*>(dst);
    const size_t count = static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height);
    bool opaque = true;
    for (size_t i = 0; i < count && opaque; ++i) opaque = px[i * 4 + 3] == 255;
    if (opaque) {
      for (size_t i = 0; i < count; ++i)
        for (size_t c = 0; c < 3; ++c) px[i * 3 + c] = px[i * 4 + c];
      kept = 3;
    }
  }
  int n = 1;
  while (in->seek_subimage(n, 0)) ++n;
  std::strncpy(format, in->format_name(), format_len - 1);
  format[format_len - 1] = '\0';
  *w = spec.width;
  *h = spec.height;
  *channels = kept;
  *bits = wide ? 16 : 8;
  *frames = n;
  *pixels = dst;
  return 0;
}

__attribute__((visibility("default"))) int p3ds_oiio_write_stored(const char* path, int w, int h,
                                                                  int channels, int bits, int n,
                                                                  const void* const* frames, char* err,
                                                                  size_t err_len) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out)
    return fail(err, err_len, "no OpenImageIO writer for " + std::string(path) + ": " + OIIO::geterror());
  const OIIO::TypeDesc type = bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  OIIO::ImageSpec spec(w, h, channels, type);
  if (channels == 2 || channels == 4) spec.alpha_channel = channels - 1;
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (n > 1 && !out->supports("multiimage")) return fail(err, err_len, "the format holds one frame only");
  std::vector<OIIO::ImageSpec> specs(static_cast<size_t>(n), spec);
  if (!(n > 1 ? out->open(path, n, specs.data()) : out->open(path, spec)))
    return fail(err, err_len, out->geterror());
  for (int i = 0; i < n; ++i) {
    if (i > 0 && !out->open(path, spec, OIIO::ImageOutput::AppendSubimage))
      return fail(err, err_len, out->geterror());
    if (!out->write_image(type, frames[i])) return fail(err, err_len, out->geterror());
  }
  if (!out->close()) return fail(err, err_len, out->geterror());
  return 0;
}

__attribute__((visibility("default"))) void p3ds_oiio_free(void* p) { std::free(p); }

__attribute__((visibility("default"))) void p3ds_oiio_free_strings(char** strings, int n) {
  if (!strings) return;
  for (int i = 0; i < n; ++i) std::free(strings[i]);
  std::free(strings);
}

__attribute__((visibility("default"))) int p3ds_oiio_text(float* rgb, int w, int h, int x, int y,
                                                          const char* text, int font_size,
                                                          const float* color3, char* err, size_t err_len) {
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf buf(spec, rgb);  // wraps the caller's pixels
  const float color[3] = {color3[0], color3[1], color3[2]};
  // DejaVu Sans is on every Debian desktop; OpenImageIO falls back to its own search otherwise.
  bool ok = OIIO::ImageBufAlgo::render_text(buf, x, y, text, font_size, "DejaVuSans", color);
  if (!ok) ok = OIIO::ImageBufAlgo::render_text(buf, x, y, text, font_size, "", color);
  if (!ok) return fail(err, err_len, buf.geterror());
  return 0;
}

}  // extern "C"
