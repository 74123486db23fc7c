#pragma once
// Images in memory and on disk (docs/SCENE.md, "Output by extension").
//
// ImageF is a float RGB image, row-major, y down (row 0 is the top of the picture), values in
// display space (no gamma is applied anywhere). PNG is written with libpng directly; EXR writing
// and texture reading go through OpenImageIO, which lives in a separate plugin
// (libp3ds_oiio_plugin.so) loaded with dlopen() on first use, so a program that only writes PNGs
// never pays OpenImageIO's ~200 ms start-up (docs/PERFORMANCE.md "Floors"). The plugin is
// looked for at $P3DS_OIIO_PLUGIN (a file path; when set, the only place looked at), else next
// to the executable in ../lib/phong3ds/ (the installed layout), in its own folder, and in the
// build tree.
#include <cstdint>
#include <filesystem>
#include <glm/vec3.hpp>
#include <string>
#include <utility>
#include <vector>

namespace p3ds {

struct ImageF {
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 floats per pixel, width*height pixels

  ImageF() = default;
  ImageF(int w, int h, glm::vec3 fill = glm::vec3(0.0f));
  glm::vec3 at(int x, int y) const {
    const float* p = &rgb[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, glm::vec3 c) {
    float* p = &rgb[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3];
    p[0] = c.x;
    p[1] = c.y;
    p[2] = c.z;
  }
  bool empty() const { return width <= 0 || height <= 0; }
};

// Key/value pairs stored as PNG tEXt chunks and EXR string attributes ("phong3ds:spp" → "16").
using ImageMetadata = std::vector<std::pair<std::string, std::string>>;

// The 8-bit value of a display-space channel: clamp to [0,1], ×255, round to nearest.
// NaN gives 0 (no NaN reaches a file, docs/MODEL.md §7).
uint8_t toByte(float v);
// toByte() of each of n values, written as selects so that the loop vectorises (a call per
// channel costs ~6 % of a 1-spp swatch).
void toBytes(const float* in, uint8_t* out, size_t n);

enum class ImageFormat { Png, Exr, Unknown };
// From the extension, case-insensitive: .png → Png, .exr → Exr, else Unknown.
ImageFormat imageFormatFor(const std::filesystem::path& path);

// zlib level of every PNG written: 1 encodes a 256² render in ≈ 1.8 ms against ≈ 5.7 ms at
// zlib's default 6 (docs/PERFORMANCE.md "Floors"), for larger files (a 256² swatch: 21.6 KB
// with the Up filter used for every row, against 18 KB) — a preview tool's images are written
// far more often than they are kept.
inline constexpr int kDefaultPngCompression = 1;

// Writes an 8-bit RGB PNG (zlib level `compression`, 0–9) atomically (core/atomic_file.h),
// refusing to overwrite any of `inputs`. Returns "" on success, else a one-line reason.
std::string writePng(const std::filesystem::path& path, const ImageF& image, const ImageMetadata& meta = {},
                     const std::vector<std::filesystem::path>& inputs = {},
                     int compression = kDefaultPngCompression);
// Encodes a PNG into memory (for tests and for writers that compose files).
std::string encodePng(const ImageF& image, const ImageMetadata& meta, std::vector<uint8_t>& out,
                      int compression = kDefaultPngCompression);
// Decodes an 8-bit RGB/RGBA/grey PNG into an ImageF (values byte/255) and its text chunks.
// Returns "" on success. (libpng only; used by tests and by the texture loader for .png files.)
std::string decodePng(const std::vector<uint8_t>& bytes, ImageF& out, ImageMetadata* meta = nullptr);

// Writes a 32-bit float RGB EXR (values unclamped; NaN/Inf replaced by 0) atomically through the
// OpenImageIO plugin. Returns "" on success, else a one-line reason (also when the plugin is missing).
std::string writeExr(const std::filesystem::path& path, const ImageF& image, const ImageMetadata& meta = {},
                     const std::vector<std::filesystem::path>& inputs = {});
// Reads an EXR back (float RGB) through the plugin, with its string attributes. "" on success.
std::string readExr(const std::filesystem::path& path, ImageF& out, ImageMetadata* meta = nullptr);

// By extension: .png → writePng, .exr → writeExr; anything else is an error.
std::string writeImage(const std::filesystem::path& path, const ImageF& image, const ImageMetadata& meta = {},
                       const std::vector<std::filesystem::path>& inputs = {});

// Reads any image OpenImageIO can read (texture maps: PNG, JPEG, TGA, BMP, TIFF, EXR, ...) as
// float RGB in [0,1] for 8/16-bit files (grey is replicated, alpha dropped). "" on success.
std::string readImage(const std::filesystem::path& path, ImageF& out);

// Pixels as a file stores them, for conversions that must not change a value: `bits` 8 (one
// byte per channel) or 16 (native-endian uint16 in pairs of bytes), `channels` 1 (grey), 2 (grey
// + alpha), 3 (RGB) or 4 (RGBA), alpha unassociated, rows top first.
struct StoredImage {
  int width = 0, height = 0, channels = 0, bits = 8;
  std::vector<uint8_t> data;  // width·height·channels·bits/8 bytes
  int frames = 1;             // subimages in the source (a GIF's frames); data is the first
  std::string format;         // OpenImageIO's name of the source format ("targa", "bmp", ...)
  size_t sampleCount() const {
    return static_cast<size_t>(width) * static_cast<size_t>(height) * static_cast<size_t>(channels);
  }
};
// Reads the first frame of any image OpenImageIO can read, through the plugin: 8-bit sources
// give 8 bits, anything deeper (16-bit, half, float clamped to [0,1]) 16; more than 4 channels
// give RGB(A). "" on success.
std::string readStoredImage(const std::filesystem::path& path, StoredImage& out);
// Writes frames (all of one size and layout) in the format of path's extension, through the
// plugin (several frames only where the format holds them, as GIF). For test fixtures.
std::string writeStoredImage(const std::filesystem::path& path, const std::vector<StoredImage>& frames);
// PNG of a stored image with every value kept (bit depth, channels, alpha), zlib level 6
// (converted textures are kept, not previews). "" on success.
std::string encodeStoredPng(const StoredImage& image, std::vector<uint8_t>& out);
// Decodes a PNG keeping depth and channels (palettes expanded; depths below 8 widened to 8).
std::string decodeStoredPng(const std::vector<uint8_t>& bytes, StoredImage& out);

// A texture in a format glTF does not carry, as PNG: readStoredImage + encodeStoredPng.
// `warning` is set when something of the source is not carried (a GIF's later frames).
struct PngConversion {
  std::vector<uint8_t> png;
  std::string format;   // the source format, upper case ("TGA", "BMP", "GIF", "TIFF", ...)
  std::string warning;  // "" or one line
};
std::string convertToPng(const std::filesystem::path& path, PngConversion& out);

// Draws `text` (UTF-8) in `color` into `image` with its baseline-left at (x, y),
// font size in pixels, through the plugin's OpenImageIO text rendering. "" on success.
std::string drawText(ImageF& image, int x, int y, const std::string& text, int font_size, glm::vec3 color);

// True once the OpenImageIO plugin has been loaded into this process (tests check that PNG-only
// work never loads it).
bool oiioPluginLoaded();
// Where the plugin was found, or the reason it could not be loaded (loads it if needed).
std::string oiioPluginStatus();

}  // namespace p3ds
