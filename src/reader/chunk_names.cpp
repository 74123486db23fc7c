// Chunk id → name, from the one table in chunk_ids.h.
#include <cstdio>
#include <iterator>

#include "reader/chunk_ids.h"
#include "reader/reader.h"

namespace p3ds {

namespace {

struct NamedId {
  uint16_t id;
  const char* name;
};

#define P3DS_CHUNK_NAMED_ID(name, id) {id, #name},
constexpr NamedId kNames[] = {P3DS_CHUNK_IDS(P3DS_CHUNK_NAMED_ID)};
#undef P3DS_CHUNK_NAMED_ID

constexpr bool sortedById() {
  for (size_t i = 1; i < std::size(kNames); ++i)
    if (kNames[i - 1].id >= kNames[i].id) return false;
  return true;
}
static_assert(sortedById(),
              "P3DS_CHUNK_IDS must list each id once, in increasing order (chunkName searches it)");

}  // namespace

std::string chunkName(uint16_t id) {
  size_t lo = 0, hi = std::size(kNames);
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (kNames[mid].id == id) return kNames[mid].name;
    if (kNames[mid].id < id)
      lo = mid + 1;
    else
      hi = mid;
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(id));
  return buf;
}

}  // namespace p3ds
