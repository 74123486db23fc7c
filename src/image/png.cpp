// PNG through libpng directly (lean start-up: no OpenImageIO for the previews' own files): the
// 8-bit RGB images the tracer writes (encodePng, decodePng, writePng) and stored pixels kept
// value for value (encodeStoredPng, decodeStoredPng), for converted textures. Follows the libpng
// manual (libpng.txt, "Writing" and "Reading"): custom I/O functions over memory buffers, tEXt
// chunks via png_set_text, setjmp error handling.
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstring>

#include "core/atomic_file.h"
#include "image/image.h"
#include "image/oiio_plugin_abi.h"  // P3DS_MAX_READ_PIXELS, the limit the plugin applies too

namespace p3ds {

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

// How a PNG is written: its header fields, zlib level, row filter and write transform.
struct PngLayout {
  int width = 0, height = 0, bits = 8;
  int color_type = PNG_COLOR_TYPE_RGB;
  int level = 6;
  bool up_filter = false;  // one filter (Up) for every row instead of libpng's per-row choice
  int transforms = PNG_TRANSFORM_IDENTITY;
};

// Everything libpng may longjmp out of lives in encodeRows and decodeWith (and the bodies it
// runs), which own no C++ objects with destructors across a libpng call.
bool encodeRows(std::vector<png_bytep>& rows, const PngLayout& how, std::vector<png_text>& texts,
                std::vector<uint8_t>* out, PngErr* err) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, err, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, pngWriteData, pngFlush);
  png_set_compression_level(png, how.level);
  // Renders: one filter for every row instead of libpng's per-row trial of all five is faster,
  // and for renders smaller too (a 256² swatch at level 1: 21.6 KB with Up, 28.4 KB adaptive).
  if (how.up_filter) png_set_filter(png, 0, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(how.width), static_cast<png_uint_32>(how.height), how.bits,
               how.color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!texts.empty()) png_set_text(png, info, texts.data(), static_cast<int>(texts.size()));
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, how.transforms, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct Header {
  png_uint_32 w = 0, h = 0;
  int depth = 0, color = 0;
};

// Reads a PNG from `cursor` up to its header, then runs body(png, info, header) to set the
// transforms and read the rows, all under one setjmp that catches libpng's errors (err->message
// says what failed). Refuses before allocating: a few bytes of IHDR can claim gigabytes of pixels.
template <typename Body>
bool decodeWith(ReadCursor* cursor, PngErr* err, Body&& body) {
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
  Header hd;
  png_get_IHDR(png, info, &hd.w, &hd.h, &hd.depth, &hd.color, nullptr, nullptr, nullptr);
  const bool small_enough = static_cast<long long>(hd.w) * hd.h <= P3DS_MAX_READ_PIXELS;
  if (small_enough)
    body(png, info, hd);
  else
    err->message = "image of " + std::to_string(hd.w) + " x " + std::to_string(hd.h) +
                   " pixels is larger than the limit of 2^26 pixels";
  png_destroy_read_struct(&png, &info, nullptr);
  return small_enough;
}

bool littleEndian() {
  const uint16_t one = 1;
  return *reinterpret_cast<const uint8_t*>(&one) == 1;
}

struct Decoded {
  png_uint_32 w = 0, h = 0;
  std::vector<uint8_t> pixels;  // RGB8
  std::vector<std::pair<std::string, std::string>> texts;
};

// Any PNG as 8-bit RGB: 16 bits stripped, palettes and grey expanded, alpha dropped.
bool decodeRows(ReadCursor* cursor, Decoded* d, PngErr* err) {
  return decodeWith(cursor, err, [d](png_structp png, png_infop info, const Header& hd) {
    const png_uint_32 w = hd.w, h = hd.h;
    const int depth = hd.depth, color = hd.color;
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
  });
}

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

// A PNG as stored: depth and channels kept (palettes expanded, tRNS as alpha, depths below 8
// widened to 8), 16-bit samples in the machine's order.
bool decodeStoredRows(ReadCursor* cursor, StoredImage* d, PngErr* err) {
  return decodeWith(cursor, err, [d](png_structp png, png_infop info, const Header& hd) {
    const png_uint_32 w = hd.w, h = hd.h;
    const int depth = hd.depth, color = hd.color;
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (depth < 8) png_set_packing(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (depth == 16 && littleEndian()) png_set_swap(png);  // ours are in the machine's order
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
  });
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
  PngLayout how;
  how.width = image.width;
  how.height = image.height;
  how.level = std::clamp(compression, 0, 9);
  how.up_filter = true;
  if (!encodeRows(rows, how, texts, &out, &err))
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
  PngLayout how;
  how.width = image.width;
  how.height = image.height;
  how.bits = image.bits;
  how.color_type = pngColorType(image.channels);
  how.level = 6;
  // PNG stores 16-bit samples big-endian; ours are in the machine's order.
  if (image.bits == 16 && littleEndian()) how.transforms = PNG_TRANSFORM_SWAP_ENDIAN;
  std::vector<png_text> no_texts;
  if (!encodeRows(rows, how, no_texts, &out, &err))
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

}  // namespace p3ds
