// Bytes → valid UTF-8 for JSON text (json_text.h).
#include "schema/json_text.h"

#include <cstdint>

namespace p3ds {

std::string jsonText(std::string_view b) {
  std::string out;
  out.reserve(b.size());
  size_t i = 0;
  auto cont = [&](size_t k) { return i + k < b.size() && (static_cast<uint8_t>(b[i + k]) & 0xC0) == 0x80; };
  while (i < b.size()) {
    const auto c = static_cast<uint8_t>(b[i]);
    size_t n = 0;  // length of a valid UTF-8 sequence starting at i, 0 if none
    if (c < 0x80)
      n = 1;
    else if (c >= 0xC2 && c <= 0xDF && cont(1))
      n = 2;
    else if (c >= 0xE0 && c <= 0xEF && cont(1) && cont(2)) {
      const auto c1 = static_cast<uint8_t>(b[i + 1]);
      if (!(c == 0xE0 && c1 < 0xA0) && !(c == 0xED && c1 >= 0xA0)) n = 3;  // no overlongs, no surrogates
    } else if (c >= 0xF0 && c <= 0xF4 && cont(1) && cont(2) && cont(3)) {
      const auto c1 = static_cast<uint8_t>(b[i + 1]);
      if (!(c == 0xF0 && c1 < 0x90) && !(c == 0xF4 && c1 >= 0x90)) n = 4;
    }
    if (n) {
      out.append(b.substr(i, n));
      i += n;
    } else {  // Latin-1: U+0080..U+00FF as two bytes
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
      ++i;
    }
  }
  return out;
}

}  // namespace p3ds
