// libFuzzer target: read3ds() on arbitrary bytes, with the full options and materialsOnly(),
// then the invariants of invariants.h (a violation aborts, so libFuzzer records the input).
#include <cstdio>
#include <cstdlib>

#include "invariants.h"
#include "reader/reader.h"

namespace {

void fail(const std::vector<std::string>& v, const char* what) {
  if (v.empty()) return;
  std::fprintf(stderr, "invariant violated (%s):\n", what);
  for (const auto& s : v) std::fprintf(stderr, "  %s\n", s.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::span<const uint8_t> bytes(data, size);
  const std::string name = "fuzz.3ds";
  p3ds::ReadResult full = p3ds::read3ds(bytes, name);
  fail(p3ds::fuzz::checkReadResult(full, size, name, false), "full read");
  p3ds::ReadResult only = p3ds::read3ds(bytes, name, p3ds::ReadOptions::materialsOnly());
  fail(p3ds::fuzz::checkReadResult(only, size, name, true), "materialsOnly read");
  if (full.ok != only.ok) fail({"ok differs between full and materialsOnly reads"}, "options");
  fail(p3ds::fuzz::compareMaterials(full.file, only.file), "materialsOnly vs full");
  // Shallow nesting limit: must still terminate and keep the invariants.
  p3ds::ReadOptions shallow;
  shallow.max_depth = 3;
  p3ds::ReadResult s = p3ds::read3ds(bytes, name, shallow);
  fail(p3ds::fuzz::checkReadResult(s, size, name, false), "max_depth 3 read");
  if (size >= 2) (void)p3ds::chunkName(static_cast<uint16_t>(data[0] | (data[1] << 8)));
  return 0;
}
