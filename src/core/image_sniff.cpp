// Magic numbers of the formats OpenImageIO reads, from each format's specification; TGA has
// none, so its header is checked field by field.
#include "core/image_sniff.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace p3ds {
namespace {

uint16_t le16(const unsigned char* b) { return static_cast<uint16_t>(b[0] | (b[1] << 8)); }
uint32_t le32(const unsigned char* b) {
  return static_cast<uint32_t>(b[0]) | (static_cast<uint32_t>(b[1]) << 8) |
         (static_cast<uint32_t>(b[2]) << 16) | (static_cast<uint32_t>(b[3]) << 24);
}

// Truevision TGA 2.0 specification, "Header": no magic number, so every field is checked.
bool plausibleTga(const unsigned char* b, size_t n, uint64_t file_size) {
  if (n < 18) return false;
  const unsigned id_len = b[0], cmap_type = b[1], type = b[2];
  if (cmap_type > 1) return false;
  if (type != 1 && type != 2 && type != 3 && type != 9 && type != 10 && type != 11) return false;
  if ((type == 1 || type == 9) != (cmap_type == 1)) return false;
  const unsigned cmap_len = le16(b + 5), cmap_bits = b[7];
  if (cmap_type == 1 &&
      (cmap_len == 0 || (cmap_bits != 15 && cmap_bits != 16 && cmap_bits != 24 && cmap_bits != 32)))
    return false;
  const uint64_t w = le16(b + 12), h = le16(b + 14);
  const unsigned bpp = b[16], desc = b[17];
  if (w == 0 || h == 0) return false;
  if (bpp != 8 && bpp != 15 && bpp != 16 && bpp != 24 && bpp != 32) return false;
  if ((desc & 0xC0) != 0 || (desc & 0x0F) > 8) return false;
  const uint64_t cmap_bytes = cmap_type == 1 ? cmap_len * ((cmap_bits + 7) / 8) : 0;
  const uint64_t pixels = type < 9 ? w * h * ((bpp + 7) / 8) : 1;  // RLE: at least one packet
  return file_size >= 18 + id_len + cmap_bytes + pixels;
}

std::string sniffBytes(const unsigned char* b, size_t n, uint64_t file_size) {
  auto starts = [&](const char* magic, size_t len) { return n >= len && std::memcmp(b, magic, len) == 0; };
  if (starts("\x89PNG\r\n\x1a\n", 8)) return "PNG";
  if (starts("\xFF\xD8\xFF", 3)) return "JPEG";
  if (starts("GIF87a", 6) || starts("GIF89a", 6)) return "GIF";
  if (starts("BM", 2) && n >= 18) {
    const uint32_t dib = le32(b + 14);
    if (dib == 12 || dib == 16 || dib == 40 || dib == 52 || dib == 56 || dib == 64 || dib == 108 ||
        dib == 124)
      return "BMP";
  }
  if (starts("II*\0", 4) || starts("MM\0*", 4) || starts("II+\0", 4) || starts("MM\0+", 4)) return "TIFF";
  if (starts("DDS ", 4) && n >= 8 && le32(b + 4) == 124) return "DDS";
  if (starts("8BPS", 4) && n >= 6 && b[4] == 0 && (b[5] == 1 || b[5] == 2)) return "PSD";
  if (starts("\x76\x2F\x31\x01", 4)) return "EXR";
  if (starts("#?RADIANCE", 10) || starts("#?RGBE", 6)) return "HDR";
  if (n >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7' &&
      (b[2] == ' ' || b[2] == '\n' || b[2] == '\r' || b[2] == '\t'))
    return "PNM";
  if (n >= 3 && b[0] == 0x01 && b[1] == 0xDA && b[2] <= 1) return "SGI";
  if (starts("\0\0\1\0", 4) && n >= 6 && le16(b + 4) > 0) return "ICO";
  if (starts("RIFF", 4) && n >= 12 && std::memcmp(b + 8, "WEBP", 4) == 0) return "WEBP";
  if (starts("\0\0\0\x0CjP  \r\n\x87\n", 12) || starts("\xFF\x4F\xFF\x51", 4)) return "JPEG 2000";
  if (plausibleTga(b, n, file_size)) return "TGA";
  return {};
}

}  // namespace

std::string sniffImage(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};
  unsigned char b[32];
  size_t n = 0;
  while (n < sizeof b) {
    const ssize_t r = ::read(fd, b + n, sizeof b - n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    n += static_cast<size_t>(r);
  }
  struct stat st {};
  const uint64_t size = ::fstat(fd, &st) == 0 ? static_cast<uint64_t>(st.st_size) : 0;
  ::close(fd);
  return sniffBytes(b, n, size);
}

}  // namespace p3ds
