#pragma once
// Pixels for image fixtures: every value differs from its neighbours, so a conversion that
// moves, drops or rounds one sample shows up in a byte comparison.
#include <cstdint>
#include <cstring>

#include "image/image.h"

namespace p3ds::fixtures {

// A w × h image of `channels` channels at `bits` 8 or 16, filled from a fixed integer hash
// (xorshift32 from `seed`); `levels` > 0 limits each channel to that many values evenly spread
// over the range (a GIF's palette holds at most 256 colours).
inline StoredImage hashedPixels(int w, int h, int channels, int bits, int levels = 0, uint32_t seed = 1) {
  StoredImage im;
  im.width = w;
  im.height = h;
  im.channels = channels;
  im.bits = bits;
  im.data.resize(im.sampleCount() * static_cast<size_t>(bits / 8));
  uint32_t s = seed * 2654435761u + 1;  // + 1: never the all-zero state, where xorshift stays
  for (size_t i = 0; i < im.sampleCount(); ++i) {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    uint32_t v = s;
    if (levels > 0)
      v = (v % static_cast<uint32_t>(levels)) * (bits == 16 ? 65535u : 255u) /
          static_cast<uint32_t>(levels - 1);
    if (bits == 16) {
      const uint16_t x = static_cast<uint16_t>(v);
      std::memcpy(&im.data[i * 2], &x, 2);
    } else {
      im.data[i] = static_cast<uint8_t>(v);
    }
  }
  return im;
}

}  // namespace p3ds::fixtures
