#pragma once
// Structure-aware, deterministic mutations of .3ds bytes for the mutation test and the fuzz
// seed preparation (tests/fuzz/README.md).
//
// A mutant is one to three operations applied to a copy of the input, chosen by a 64-bit seed
// (splitmix64, so the same seed gives the same bytes on every platform and standard library):
//   BitFlip       flip 1..8 random bits anywhere
//   LengthEdit    set one chunk's length field to a hostile value (0, 1, 5, 6, len±1, past the
//                 parent's end, 0x7FFFFFFF, 0xFFFFFFFF, random)
//   Truncate      cut the file at a random byte or at a chunk boundary ± 1
//   Duplicate     copy a chunk right after itself (ancestor lengths fixed up or not, 50/50)
//   Swap          exchange two sibling chunks (parent lengths stay right)
//   ZeroCount     set an element count (POINT_ARRAY, POINT_FLAG_ARRAY, FACE_ARRAY, TEX_VERTS,
//                 MSH_MAT_GROUP, SMOOTH_GROUP-less) to 0, 1, 0xFFFF or count ± 1
//   HostileValue  overwrite 4 aligned payload bytes with NaN, ±Inf, −0, 1e38, 0x7FFF/0x8000
// Chunks are found by a lenient walk of the known containers (the same layout as
// reader/raw3ds.h describes); unknown payloads are treated as leaves.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace p3ds::fuzz {

enum class MutationKind : uint8_t { BitFlip, LengthEdit, Truncate, Duplicate, Swap, ZeroCount, HostileValue };
inline constexpr size_t kMutationKindCount = 7;
const char* mutationKindName(MutationKind k);

// One chunk found by the lenient walk.
struct ChunkSpan {
  size_t offset = 0;  // header position
  size_t length = 0;  // declared length clamped to the parent's end
  uint16_t id = 0;
  int parent = -1;  // index into the span list, -1 for a top-level chunk
  int depth = 0;
};

// Walks `bytes` as chunks (top level = the whole buffer). Never reads out of bounds; stops at
// lengths < 6; depth-limited to 64.
std::vector<ChunkSpan> walkChunks(const std::vector<uint8_t>& bytes);

// splitmix64: tiny, fast, identical everywhere.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next();
  // Uniform-enough integer in [0, n) (n > 0). Modulo bias is irrelevant here.
  size_t below(size_t n) { return static_cast<size_t>(next() % n); }
  bool coin() { return (next() & 1u) != 0; }

 private:
  uint64_t state_;
};

struct Mutant {
  std::vector<uint8_t> bytes;
  std::vector<MutationKind> applied;  // the operations, in order
  std::string describe() const;       // "LengthEdit+Swap"
};

// Applies 1..3 operations chosen by `seed`. The result may equal the input (e.g. an empty file).
Mutant mutate(const std::vector<uint8_t>& input, uint64_t seed);
// Applies exactly one operation of the given kind (falls back to BitFlip when the kind does not
// apply, e.g. Swap in a file without sibling chunks).
std::vector<uint8_t> mutateOnce(const std::vector<uint8_t>& input, MutationKind kind, Rng& rng);

}  // namespace p3ds::fuzz
