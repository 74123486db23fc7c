// Deterministic structure-aware mutator; see mutate.h. Chunk layout from
// docs/FORMAT_3DS.md §2–§4.
#include "mutate.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace p3ds::fuzz {
namespace {

uint16_t rd16(const std::vector<uint8_t>& b, size_t o) {
  return static_cast<uint16_t>(b[o] | (b[o + 1] << 8));
}
uint32_t rd32(const std::vector<uint8_t>& b, size_t o) {
  return static_cast<uint32_t>(b[o]) | (static_cast<uint32_t>(b[o + 1]) << 8) |
         (static_cast<uint32_t>(b[o + 2]) << 16) | (static_cast<uint32_t>(b[o + 3]) << 24);
}
void wr16(std::vector<uint8_t>& b, size_t o, uint16_t v) {
  b[o] = static_cast<uint8_t>(v);
  b[o + 1] = static_cast<uint8_t>(v >> 8);
}
void wr32(std::vector<uint8_t>& b, size_t o, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[o + static_cast<size_t>(i)] = static_cast<uint8_t>(v >> (8 * i));
}

// Bytes of fixed data before the sub-chunks of a container; -1: not a container;
// -2: a C string comes first (NAMED_OBJECT); -3: uint16 n + n*8 bytes (FACE_ARRAY).
int childPrefix(uint16_t id) {
  switch (id) {
    case 0x4D4D:
    case 0x3DAA:
    case 0x3D3D:
    case 0xAFFF:
    case 0x4100:
    case 0xB000:
    case 0x2100:
    case 0x1200:  // containers
    case 0xA010:
    case 0xA020:
    case 0xA030:  // colours
    case 0xA040:
    case 0xA041:
    case 0xA042:
    case 0xA050:
    case 0xA052:
    case 0xA053:
    case 0xA084:
    case 0xA200:
    case 0xA204:
    case 0xA210:
    case 0xA220:
    case 0xA230:
    case 0xA33A:
    case 0xA33C:
    case 0xA33D:
    case 0xA33E:
    case 0xA340:
    case 0xA342:
    case 0xA344:
    case 0xA346:
    case 0xA348:
    case 0xA34A:
    case 0xA34C:  // maps and masks
    case 0xB001:
    case 0xB002:
    case 0xB003:
    case 0xB004:
    case 0xB005:
    case 0xB006:
    case 0xB007:
      return 0;
    case 0x4000:
      return -2;
    case 0x4120:
      return -3;
    case 0x4600:
      return 12;
    case 0x4610:
      return 20;
    case 0x4700:
      return 32;
    default:
      return -1;
  }
}

void walk(const std::vector<uint8_t>& b, size_t begin, size_t end, int parent, int depth,
          std::vector<ChunkSpan>& out) {
  if (depth > 64) return;
  size_t pos = begin;
  while (pos + 6 <= end) {
    uint16_t id = rd16(b, pos);
    uint32_t len = rd32(b, pos + 2);
    if (len < 6) return;
    size_t clamped = std::min<size_t>(len, end - pos);
    int self = static_cast<int>(out.size());
    out.push_back({pos, clamped, id, parent, depth});
    int prefix = childPrefix(id);
    size_t cbeg = pos + 6;
    size_t cend = pos + clamped;
    if (prefix == -2) {
      while (cbeg < cend && b[cbeg] != 0) ++cbeg;
      ++cbeg;
    } else if (prefix == -3) {
      if (cbeg + 2 <= cend)
        cbeg += 2 + size_t{8} * rd16(b, cbeg);
      else
        cbeg = cend;
    } else if (prefix >= 0) {
      cbeg += static_cast<size_t>(prefix);
    }
    if (prefix != -1 && cbeg < cend) walk(b, cbeg, cend, self, depth + 1, out);
    pos += clamped;
  }
}

// Offsets of uint16 element counts inside the spans (POINT_ARRAY etc.).
std::vector<size_t> countFields(const std::vector<uint8_t>& b, const std::vector<ChunkSpan>& spans) {
  std::vector<size_t> out;
  for (const auto& s : spans) {
    size_t p = s.offset + 6;
    size_t end = s.offset + s.length;
    switch (s.id) {
      case 0x4110:
      case 0x4111:
      case 0x4120:
      case 0x4140:
        if (p + 2 <= end) out.push_back(p);
        break;
      case 0x4130: {  // MSH_MAT_GROUP: name, then the count
        while (p < end && b[p] != 0) ++p;
        ++p;
        if (p + 2 <= end) out.push_back(p);
        break;
      }
      default:
        break;
    }
  }
  return out;
}

void bitFlip(std::vector<uint8_t>& b, Rng& rng) {
  if (b.empty()) {
    b.push_back(static_cast<uint8_t>(rng.next()));
    return;
  }
  size_t n = 1 + rng.below(8);
  for (size_t i = 0; i < n; ++i) b[rng.below(b.size())] ^= static_cast<uint8_t>(1u << rng.below(8));
}

size_t parentEnd(const std::vector<ChunkSpan>& spans, const ChunkSpan& s, size_t file_size) {
  if (s.parent < 0) return file_size;
  const auto& p = spans[static_cast<size_t>(s.parent)];
  return p.offset + p.length;
}

// Grows the declared lengths of every ancestor of `idx` by `delta` (after an insertion).
void growAncestors(std::vector<uint8_t>& b, const std::vector<ChunkSpan>& spans, int idx, uint32_t delta) {
  for (int a = spans[static_cast<size_t>(idx)].parent; a >= 0; a = spans[static_cast<size_t>(a)].parent) {
    size_t o = spans[static_cast<size_t>(a)].offset + 2;
    wr32(b, o, rd32(b, o) + delta);
  }
}

}  // namespace

const char* mutationKindName(MutationKind k) {
  switch (k) {
    case MutationKind::BitFlip:
      return "BitFlip";
    case MutationKind::LengthEdit:
      return "LengthEdit";
    case MutationKind::Truncate:
      return "Truncate";
    case MutationKind::Duplicate:
      return "Duplicate";
    case MutationKind::Swap:
      return "Swap";
    case MutationKind::ZeroCount:
      return "ZeroCount";
    case MutationKind::HostileValue:
      return "HostileValue";
  }
  return "?";
}

std::vector<ChunkSpan> walkChunks(const std::vector<uint8_t>& bytes) {
  std::vector<ChunkSpan> out;
  walk(bytes, 0, bytes.size(), -1, 0, out);
  return out;
}

uint64_t Rng::next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::string Mutant::describe() const {
  std::string s;
  for (auto k : applied) {
    if (!s.empty()) s += '+';
    s += mutationKindName(k);
  }
  return s;
}

std::vector<uint8_t> mutateOnce(const std::vector<uint8_t>& input, MutationKind kind, Rng& rng) {
  std::vector<uint8_t> b = input;
  const auto spans = walkChunks(b);
  switch (kind) {
    case MutationKind::BitFlip:
      bitFlip(b, rng);
      return b;
    case MutationKind::LengthEdit: {
      if (spans.empty()) break;
      const auto& s = spans[rng.below(spans.size())];
      size_t pend = parentEnd(spans, s, b.size());
      const uint32_t len = static_cast<uint32_t>(s.length);
      const uint32_t choices[] = {0u,
                                  1u,
                                  5u,
                                  6u,
                                  len - 1u,
                                  len + 1u,
                                  static_cast<uint32_t>(pend - s.offset + 1 + rng.below(64)),
                                  0x7FFFFFFFu,
                                  0xFFFFFFFFu,
                                  static_cast<uint32_t>(rng.next())};
      wr32(b, s.offset + 2, choices[rng.below(std::size(choices))]);
      return b;
    }
    case MutationKind::Truncate: {
      if (b.empty()) break;
      size_t cut;
      if (!spans.empty() && rng.coin()) {
        const auto& s = spans[rng.below(spans.size())];
        size_t edge = rng.coin() ? s.offset : s.offset + s.length;
        cut = std::min(b.size() - 1, edge + rng.below(3) - std::min<size_t>(edge, 1));
      } else {
        cut = rng.below(b.size());
      }
      b.resize(cut);
      return b;
    }
    case MutationKind::Duplicate: {
      if (spans.empty()) break;
      int idx = static_cast<int>(rng.below(spans.size()));
      const auto& s = spans[static_cast<size_t>(idx)];
      if (s.parent < 0 && s.length > (size_t{1} << 20)) break;  // keep mutants small
      std::vector<uint8_t> copy(b.begin() + static_cast<std::ptrdiff_t>(s.offset),
                                b.begin() + static_cast<std::ptrdiff_t>(s.offset + s.length));
      if (rng.coin()) growAncestors(b, spans, idx, static_cast<uint32_t>(copy.size()));
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(s.offset + s.length), copy.begin(), copy.end());
      return b;
    }
    case MutationKind::Swap: {
      // Pick a chunk with a following sibling; swap the two ranges.
      std::vector<std::pair<size_t, size_t>> pairs;
      std::vector<int> last_child(spans.size() + 1, -1);  // by parent index + 1
      for (size_t j = 0; j < spans.size(); ++j) {
        int& prev = last_child[static_cast<size_t>(spans[j].parent + 1)];
        if (prev >= 0) pairs.emplace_back(static_cast<size_t>(prev), j);  // immediate siblings
        prev = static_cast<int>(j);
      }
      if (pairs.empty()) break;
      auto [i, j] = pairs[rng.below(pairs.size())];
      const auto& x = spans[i];
      const auto& y = spans[j];
      if (x.offset + x.length > y.offset) break;
      std::vector<uint8_t> out(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(x.offset));
      auto at = [&](size_t o) { return b.begin() + static_cast<std::ptrdiff_t>(o); };
      out.insert(out.end(), at(y.offset), at(y.offset + y.length));
      out.insert(out.end(), at(x.offset + x.length), at(y.offset));
      out.insert(out.end(), at(x.offset), at(x.offset + x.length));
      out.insert(out.end(), at(y.offset + y.length), b.end());
      return out;
    }
    case MutationKind::ZeroCount: {
      auto fields = countFields(b, spans);
      if (fields.empty()) break;
      size_t o = fields[rng.below(fields.size())];
      uint16_t n = rd16(b, o);
      const uint16_t choices[] = {
          0, 1, 0xFFFF, static_cast<uint16_t>(n + 1), static_cast<uint16_t>(n - 1), 0x8000};
      wr16(b, o, choices[rng.below(std::size(choices))]);
      return b;
    }
    case MutationKind::HostileValue: {
      if (spans.empty() || b.size() < 10) break;
      const auto& s = spans[rng.below(spans.size())];
      if (s.length < 10) break;
      size_t o = s.offset + 6 + 4 * rng.below((s.length - 6) / 4);
      if (o + 4 > b.size()) break;
      float f;
      switch (rng.below(7)) {
        case 0:
          f = std::numeric_limits<float>::quiet_NaN();
          break;
        case 1:
          f = std::numeric_limits<float>::infinity();
          break;
        case 2:
          f = -std::numeric_limits<float>::infinity();
          break;
        case 3:
          f = -0.0f;
          break;
        case 4:
          f = 1e38f;
          break;
        case 5:
          f = -1e38f;
          break;
        default:
          f = std::numeric_limits<float>::denorm_min();
          break;
      }
      uint32_t u;
      std::memcpy(&u, &f, 4);
      if (rng.below(4) == 0) u = rng.coin() ? 0x00007FFFu : 0x00008000u;  // int16 extremes
      wr32(b, o, u);
      return b;
    }
  }
  bitFlip(b, rng);  // the kind did not apply
  return b;
}

Mutant mutate(const std::vector<uint8_t>& input, uint64_t seed) {
  Rng rng(seed);
  Mutant m;
  m.bytes = input;
  size_t ops = 1 + rng.below(3);
  for (size_t i = 0; i < ops; ++i) {
    auto k = static_cast<MutationKind>(rng.below(kMutationKindCount));
    m.bytes = mutateOnce(m.bytes, k, rng);
    m.applied.push_back(k);
  }
  return m;
}

}  // namespace p3ds::fuzz
