#pragma once
// Which image format a file holds, from its first bytes: the texture lookup (paths.h) counts
// only files that are images, whatever their names say.
#include <filesystem>
#include <string>

namespace p3ds {

// The image format a file's first bytes announce, or "" when they are not an image header:
// "PNG", "JPEG", "BMP", "GIF", "TIFF", "TGA" (no magic number: an 18-byte header with a known
// image type, pixel depth and non-zero size, and a file long enough for it), "DDS", "PSD",
// "EXR", "HDR", "PNM", "SGI", "ICO", "WEBP", "JPEG 2000". Reads at most 32 bytes.
std::string sniffImage(const std::filesystem::path& file);

}  // namespace p3ds
