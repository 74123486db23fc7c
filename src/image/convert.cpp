// A texture in a format glTF does not carry, as a PNG of exactly its stored pixels (image.h
// convertToPng): read through the plugin, encoded by libpng.
#include <algorithm>
#include <cctype>

#include "image/image.h"

namespace p3ds {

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

}  // namespace p3ds
