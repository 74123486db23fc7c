// Float images, their 8-bit values and the choice of writer by extension. The writers: PNG
// through libpng (png.cpp); EXR, texture reading, stored pixels and text through the
// OpenImageIO plugin (plugin.cpp); foreign textures to PNG (convert.cpp).
#include "image/image.h"

#include <algorithm>
#include <cctype>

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

}  // namespace p3ds
