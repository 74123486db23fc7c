#pragma once
// Helpers for the reader tests: files built chunk by chunk with writer3ds, so every expected
// value in a test is the literal the test wrote.
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "reader/reader.h"
#include "writer3ds/writer3ds.h"

namespace p3ds::test {

using Body = std::function<void(w3ds::ChunkWriter&)>;

// M3DMAGIC { MDATA { body } }
inline std::vector<uint8_t> inMdata(const Body& body) {
  w3ds::ChunkWriter w;
  w.open(chunk::M3DMAGIC);
  w.open(chunk::MDATA);
  body(w);
  w.close();
  w.close();
  return w.take();
}

// M3DMAGIC { MDATA { MAT_ENTRY { body } } }
inline std::vector<uint8_t> oneMaterial(const Body& body) {
  return inMdata([&](w3ds::ChunkWriter& w) {
    w.open(chunk::MAT_ENTRY);
    body(w);
    w.close();
  });
}

inline ReadResult readBytes(const std::vector<uint8_t>& b, const ReadOptions& o = {}) {
  return read3ds(b, "test.3ds", o);
}

// The single material of a oneMaterial() file, asserting a clean read.
inline raw::Material readOneMaterial(const std::vector<uint8_t>& b) {
  ReadResult r = readBytes(b);
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.items().empty())
      << (r.diagnostics.items().empty() ? "" : r.diagnostics.items()[0].str());
  EXPECT_EQ(r.file.materials.size(), 1u);
  return r.file.materials.empty() ? raw::Material{} : r.file.materials[0];
}

inline std::string allDiagnostics(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d.items()) s += x.str() + "\n";
  return s;
}

inline bool hasDiagnostic(const Diagnostics& d, Severity sev, const std::string& where_part,
                          const std::string& msg_part) {
  for (const auto& x : d.items())
    if (x.severity == sev && x.where.find(where_part) != std::string::npos &&
        x.message.find(msg_part) != std::string::npos)
      return true;
  return false;
}

}  // namespace p3ds::test
