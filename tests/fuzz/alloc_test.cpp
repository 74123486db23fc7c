// Limits: a count in the file never drives an allocation larger than the bytes present
// (docs/FORMAT_3DS.md §1.1, rule 4).
//
// This binary replaces the global operator new with one that records the largest single
// request while `g_tracking` is set, so each test can state: reading these N bytes asked for
// no block larger than B. The files are spelled out byte by byte here (not made with
// writer3ds) so the test does not depend on the code it checks.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "image/image.h"
#include "reader/reader.h"

namespace {
std::atomic<bool> g_tracking{false};
std::atomic<size_t> g_largest{0};
std::atomic<size_t> g_total{0};

void note(size_t n) {
  if (!g_tracking.load(std::memory_order_relaxed)) return;
  g_total.fetch_add(n, std::memory_order_relaxed);
  size_t prev = g_largest.load(std::memory_order_relaxed);
  while (n > prev && !g_largest.compare_exchange_weak(prev, n, std::memory_order_relaxed)) {
  }
}
}  // namespace

// GCC sees malloc'd memory reach free() through the inlined std::allocator and warns; the
// pairing here is consistent (every operator new is malloc, every delete free).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
// While tracking, a request above this is recorded and refused (bad_alloc) instead of letting a
// hostile file make the test machine allocate gigabytes.
constexpr size_t kRefuseAbove = size_t{256} << 20;

void* operator new(size_t n) {
  note(n);
  if (g_tracking.load(std::memory_order_relaxed) && n > kRefuseAbove) throw std::bad_alloc();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }

namespace {

struct Bytes {
  std::vector<uint8_t> b;
  Bytes& u8(unsigned v) {
    b.push_back(static_cast<uint8_t>(v));
    return *this;
  }
  Bytes& u16(unsigned v) { return u8(v & 0xFF).u8((v >> 8) & 0xFF); }
  Bytes& u32(uint32_t v) { return u16(v & 0xFFFF).u16(v >> 16); }
  Bytes& str(const char* s) {
    while (*s) u8(static_cast<unsigned char>(*s++));
    return u8(0);
  }
  Bytes& raw(const std::vector<uint8_t>& v) {
    b.insert(b.end(), v.begin(), v.end());
    return *this;
  }
};

// A chunk with the given payload; length = 6 + payload.
std::vector<uint8_t> chunk(uint16_t id, const std::vector<uint8_t>& payload) {
  Bytes c;
  c.u16(id).u32(static_cast<uint32_t>(6 + payload.size())).raw(payload);
  return c.b;
}

// M3DMAGIC / MDATA / NAMED_OBJECT "box" / N_TRI_OBJECT / <leaf>
std::vector<uint8_t> inMesh(const std::vector<uint8_t>& leaf) {
  Bytes obj;
  obj.str("box").raw(chunk(0x4100, leaf));
  return chunk(0x4D4D, chunk(0x3D3D, chunk(0x4000, obj.b)));
}

struct Measured {
  size_t largest = 0, total = 0;
  p3ds::ReadResult result;
};

Measured measure(const std::vector<uint8_t>& file) {
  Measured m;
  g_largest = 0;
  g_total = 0;
  g_tracking = true;
  m.result = p3ds::read3ds(file, "claims.3ds");
  g_tracking = false;
  m.largest = g_largest;
  m.total = g_total;
  return m;
}

// What any read of a tiny file may allocate: names, diagnostics, chunk paths. A point array
// of 65 535 vertices would be 786 420 bytes, a face array 524 280.
constexpr size_t kSmallBlock = 4096;

TEST(AllocLimits, TheCounterSeesALargeAllocation) {
  // Without this the other tests could pass with a counter that never counts.
  g_largest = 0;
  g_tracking = true;
  auto* v = new std::vector<uint8_t>(1u << 20);
  g_tracking = false;
  EXPECT_GE(g_largest.load(), size_t{1} << 20);
  delete v;
}

TEST(AllocLimits, PointArrayClaiming65535VerticesIn10BytesAllocatesNothingBig) {
  Bytes leaf;
  leaf.u16(0xFFFF).u16(0x1234);  // count 65 535, then 2 bytes: 10 bytes with the header
  std::vector<uint8_t> pa = chunk(0x4110, leaf.b);
  ASSERT_EQ(pa.size(), 10u);
  Measured m = measure(inMesh(pa));
  EXPECT_TRUE(m.result.ok);
  EXPECT_TRUE(m.result.diagnostics.hasErrors()) << "a short POINT_ARRAY must be reported";
  EXPECT_LT(m.largest, kSmallBlock) << "largest single allocation";
  EXPECT_LT(m.total, 64u * 1024u) << "all allocations of the read";
  ASSERT_EQ(m.result.file.objects.size(), 1u);
  ASSERT_TRUE(m.result.file.objects[0].mesh.has_value());
  EXPECT_TRUE(m.result.file.objects[0].mesh->points.empty());
}

TEST(AllocLimits, FaceTexVertAndFlagArraysClaiming65535EntriesAllocateNothingBig) {
  for (uint16_t id : {uint16_t{0x4120}, uint16_t{0x4140}, uint16_t{0x4111}}) {
    Bytes leaf;
    leaf.u16(0xFFFF).u16(0);
    Measured m = measure(inMesh(chunk(id, leaf.b)));
    EXPECT_TRUE(m.result.diagnostics.hasErrors()) << std::hex << id;
    EXPECT_LT(m.largest, kSmallBlock) << "chunk 0x" << std::hex << id;
  }
}

TEST(AllocLimits, MaterialGroupClaiming65535FacesAllocatesNothingBig) {
  // FACE_ARRAY with one face over three points, then MSH_MAT_GROUP "m" claiming 65 535 entries.
  Bytes pts;
  pts.u16(3);
  for (int i = 0; i < 9; ++i) pts.u32(0);
  Bytes grp;
  grp.str("m").u16(0xFFFF).u16(0);
  Bytes faces;
  faces.u16(1).u16(0).u16(1).u16(2).u16(7).raw(chunk(0x4130, grp.b));
  Bytes tri;
  tri.raw(chunk(0x4110, pts.b)).raw(chunk(0x4120, faces.b));
  Bytes obj;
  obj.str("box").raw(chunk(0x4100, tri.b));
  Measured m = measure(chunk(0x4D4D, chunk(0x3D3D, chunk(0x4000, obj.b))));
  EXPECT_TRUE(m.result.diagnostics.hasErrors());
  EXPECT_LT(m.largest, kSmallBlock);
}

TEST(AllocLimits, RootClaiming4GiBAllocatesNothingBig) {
  Bytes f;
  f.u16(0x4D4D).u32(0xFFFFFFFFu).u16(0x0002).u32(10).u32(3);
  Measured m = measure(f.b);
  EXPECT_LT(m.largest, kSmallBlock);
  EXPECT_FALSE(m.result.diagnostics.items().empty()) << "an over-long root must be reported";
}

TEST(AllocLimits, DeepNestingIsBoundedAndCheap) {
  // 5000 nested containers (30 000 bytes: M3DMAGIC/MDATA/MAT_ENTRY/MAT_AMBIENT/MAT_ENTRY/...).
  // The walk must terminate, not recurse 5000 deep, and allocate in proportion to the input;
  // with a small max_depth the bound must be enforced with a diagnostic.
  const int depth = 5000;
  std::vector<uint8_t> f;
  f.reserve(static_cast<size_t>(depth) * 6);
  for (int i = 0; i < depth; ++i) {
    uint32_t len = static_cast<uint32_t>((depth - i) * 6);
    uint16_t id = i == 0 ? 0x4D4D : (i == 1 ? 0x3D3D : (i % 2 ? 0xA010 : 0xAFFF));
    Bytes h;
    h.u16(id).u32(len);
    f.insert(f.end(), h.b.begin(), h.b.end());
  }
  Measured m = measure(f);
  EXPECT_TRUE(m.result.ok);
  EXPECT_LT(m.total, 8u * 1024u * 1024u);

  p3ds::ReadOptions shallow;
  shallow.max_depth = 2;
  p3ds::ReadResult r = p3ds::read3ds(f, "deep.3ds", shallow);
  bool depth_reported = false;
  for (const auto& d : r.diagnostics.items())
    if (d.message.find("deeper than 2") != std::string::npos) depth_reported = true;
  EXPECT_TRUE(depth_reported) << "nesting deeper than max_depth must be reported";
  EXPECT_TRUE(r.file.materials.empty()) << "MAT_ENTRY at depth 3 must be skipped with max_depth 2";
}

// A 69-byte PNG whose IHDR claims 30000 × 30000 RGB8 pixels (2.7 GB decoded, 10.8 GB as
// float RGB), then one tiny IDAT. A texture named by a hostile .3ds or scene can be this: it
// must be refused by its header (a stated size limit), not allocated and then found short.
const std::vector<uint8_t> kHugePng = {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00, 0x00, 0x00, 0x0D,
                                       0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x75, 0x30, 0x00, 0x00, 0x75, 0x30,
                                       0x08, 0x02, 0x00, 0x00, 0x00, 0xE9, 0x45, 0x6F, 0xED, 0x00, 0x00, 0x00,
                                       0x0C, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9C, 0x63, 0x60, 0xA0, 0x0C, 0x00,
                                       0x00, 0x00, 0x40, 0x00, 0x01, 0xB7, 0x34, 0x7C, 0xEF, 0x00, 0x00, 0x00,
                                       0x00, 0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};

TEST(AllocLimits, PngClaiming30000x30000PixelsIsRefusedWithoutAllocatingIt) {
  ASSERT_EQ(kHugePng.size(), 69u);
  p3ds::ImageF img;
  std::string err;
  g_largest = 0;
  g_tracking = true;
  try {
    err = p3ds::decodePng(kHugePng, img);
  } catch (const std::bad_alloc&) {
    err = "<bad_alloc escaped decodePng>";
  }
  g_tracking = false;
  EXPECT_FALSE(err.empty()) << "a 69-byte PNG cannot hold 30000 x 30000 pixels";
  EXPECT_NE(err, "<bad_alloc escaped decodePng>")
      << "decodePng tried to allocate " << g_largest.load() << " bytes";
  EXPECT_LT(g_largest.load(), size_t{256} << 20) << "largest single allocation while decoding";
}

}  // namespace
