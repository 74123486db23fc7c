// The keyframer chunks (KFDATA): byte-exact fixtures built with writer3ds, read back field by
// field; hostile tracks (a key count of 2^31 with one key present, a key cut short, a header
// without its parent id) give diagnostics and keep what is there.
#include <gtest/gtest.h>

#include <cstring>

#include "fixtures.h"
#include "reader/reader.h"
#include "writer3ds/writer3ds.h"

namespace p3ds {
namespace {

using test::hasDiagnostic;
using test::readBytes;

raw::KeyHeader keyAt(int32_t frame) {
  raw::KeyHeader h;
  h.frame = frame;
  return h;
}

// A file with every keyframer chunk the reader decodes.
raw::File everyChunk() {
  raw::File f;
  f.root_id = 0x4D4D;
  f.keyframer = raw::KeyframerHeader{5, "MAXSCENE", 100};
  raw::Keyframer k;
  k.segment = std::array<int32_t, 2>{0, 90};
  k.current_frame = 12;
  raw::KeyframerNode obj;
  obj.tag = 0xB002;
  obj.node_id = 7;
  obj.header = raw::NodeHeader{"Box01", 0x4000, 0x0001, 0xFFFF};
  obj.instance_name = "copy";
  obj.pivot = glm::vec3(1, 2, 3);
  obj.bound_box = std::array<glm::vec3, 2>{glm::vec3(-1, -2, -3), glm::vec3(4, 5, 6)};
  obj.morph_smooth = 30.0f;
  raw::Track<glm::vec3> pos;
  pos.flags = 0x0003;
  pos.key_count = 2;
  raw::TrackKey<glm::vec3> p0{keyAt(0), glm::vec3(1, 2, 3)};
  raw::TrackKey<glm::vec3> p1{keyAt(30), glm::vec3(4, 5, 6)};
  p1.header.flags = 0x1F;
  p1.header.tension = 0.25f;
  p1.header.continuity = -0.5f;
  p1.header.bias = 0.75f;
  p1.header.ease_to = 0.1f;
  p1.header.ease_from = 0.2f;
  pos.keys = {p0, p1};
  obj.position = pos;
  raw::Track<raw::RotationValue> rot;
  rot.key_count = 1;
  raw::TrackKey<raw::RotationValue> r0{keyAt(0), {1.5f, glm::vec3(0, 0, 1)}};
  r0.header.flags = 0x04;  // bias only
  r0.header.bias = -1.0f;
  rot.keys = {r0};
  obj.rotation = rot;
  raw::Track<glm::vec3> scl;
  scl.key_count = 1;
  scl.keys = {{keyAt(0), glm::vec3(1, 1, 2)}};
  obj.scale = scl;
  raw::Track<std::string> morph;
  morph.key_count = 1;
  morph.keys = {{keyAt(10), "Box02"}};
  obj.morph = morph;
  raw::Track<raw::NoValue> hide;
  hide.key_count = 2;
  hide.keys = {{keyAt(5), {}}, {keyAt(9), {}}};
  obj.hide = hide;
  k.nodes.push_back(obj);

  raw::KeyframerNode cam;
  cam.tag = 0xB003;
  cam.node_id = 8;
  cam.header = raw::NodeHeader{"Camera01", 0, 0, 7};
  raw::Track<float> fov;
  fov.key_count = 1;
  fov.keys = {{keyAt(0), 45.0f}};
  cam.fov = fov;
  raw::Track<float> roll;
  roll.key_count = 1;
  roll.keys = {{keyAt(3), 12.5f}};
  cam.roll = roll;
  k.nodes.push_back(cam);

  raw::KeyframerNode spot;
  spot.tag = 0xB007;
  spot.header = raw::NodeHeader{"Spot01", 0, 0, 0xFFFF};
  raw::Track<glm::vec3> col;
  col.key_count = 1;
  col.keys = {{keyAt(0), glm::vec3(1, 0.5f, 0.25f)}};
  spot.color = col;
  raw::Track<float> hot, fall;
  hot.key_count = fall.key_count = 1;
  hot.keys = {{keyAt(0), 20.0f}};
  fall.keys = {{keyAt(0), 40.0f}};
  spot.hotspot = hot;
  spot.falloff = fall;
  k.nodes.push_back(spot);
  for (uint16_t tag : {uint16_t(0xB001), uint16_t(0xB004), uint16_t(0xB005), uint16_t(0xB006)}) {
    raw::KeyframerNode n;
    n.tag = tag;
    n.header = raw::NodeHeader{"n", 0, 0, 0xFFFF};
    k.nodes.push_back(n);
  }
  f.kfdata = k;
  return f;
}

void expectKey(const raw::KeyHeader& a, const raw::KeyHeader& b) {
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.flags, b.flags);
  EXPECT_EQ(a.tension, b.tension);
  EXPECT_EQ(a.continuity, b.continuity);
  EXPECT_EQ(a.bias, b.bias);
  EXPECT_EQ(a.ease_to, b.ease_to);
  EXPECT_EQ(a.ease_from, b.ease_from);
}

TEST(ReaderKeyframer, EveryChunkReadsBack) {
  const raw::File f = everyChunk();
  const ReadResult r = readBytes(w3ds::write3ds(f));
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.items().empty()) << test::allDiagnostics(r.diagnostics);
  ASSERT_TRUE(r.file.kfdata.has_value());
  const raw::Keyframer& k = *r.file.kfdata;
  EXPECT_EQ(k.segment, (std::array<int32_t, 2>{0, 90}));
  EXPECT_EQ(k.current_frame, 12);
  ASSERT_EQ(k.nodes.size(), 7u);
  const raw::KeyframerNode& o = k.nodes[0];
  EXPECT_EQ(o.tag, 0xB002);
  EXPECT_EQ(o.node_id, 7);
  ASSERT_TRUE(o.header);
  EXPECT_EQ(o.header->name, "Box01");
  EXPECT_EQ(o.header->flags1, 0x4000);
  EXPECT_EQ(o.header->flags2, 0x0001);
  EXPECT_EQ(o.header->parent, 0xFFFF);
  EXPECT_EQ(o.instance_name, "copy");
  EXPECT_EQ(o.pivot, glm::vec3(1, 2, 3));
  ASSERT_TRUE(o.bound_box);
  EXPECT_EQ((*o.bound_box)[1], glm::vec3(4, 5, 6));
  EXPECT_EQ(o.morph_smooth, 30.0f);
  ASSERT_TRUE(o.position);
  EXPECT_EQ(o.position->flags, 0x0003);
  EXPECT_EQ(o.position->key_count, 2u);
  ASSERT_EQ(o.position->keys.size(), 2u);
  expectKey(o.position->keys[1].header, f.kfdata->nodes[0].position->keys[1].header);
  EXPECT_EQ(o.position->keys[1].value, glm::vec3(4, 5, 6));
  ASSERT_TRUE(o.rotation);
  expectKey(o.rotation->keys[0].header, f.kfdata->nodes[0].rotation->keys[0].header);
  EXPECT_EQ(o.rotation->keys[0].value.angle, 1.5f);
  EXPECT_EQ(o.rotation->keys[0].value.axis, glm::vec3(0, 0, 1));
  EXPECT_EQ(o.scale->keys[0].value, glm::vec3(1, 1, 2));
  EXPECT_EQ(o.morph->keys[0].value, "Box02");
  EXPECT_EQ(o.hide->keys.size(), 2u);
  EXPECT_EQ(o.hide->keys[1].header.frame, 9);
  const raw::KeyframerNode& c = k.nodes[1];
  EXPECT_EQ(c.header->parent, 7);
  EXPECT_EQ(c.fov->keys[0].value, 45.0f);
  EXPECT_EQ(c.roll->keys[0].header.frame, 3);
  EXPECT_EQ(c.roll->keys[0].value, 12.5f);
  const raw::KeyframerNode& s = k.nodes[2];
  EXPECT_EQ(s.color->keys[0].value, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(s.hotspot->keys[0].value, 20.0f);
  EXPECT_EQ(s.falloff->keys[0].value, 40.0f);
  EXPECT_EQ(k.nodes[3].tag, 0xB001);
  EXPECT_EQ(k.nodes[6].tag, 0xB006);
  // And the bytes are stable: writing what was read gives the same file.
  raw::File again = r.file;
  EXPECT_EQ(w3ds::write3ds(again), w3ds::write3ds(f));
}

// M3DMAGIC { KFDATA { OBJECT_NODE_TAG { body } } }
std::vector<uint8_t> inNode(const std::function<void(w3ds::ChunkWriter&)>& body) {
  w3ds::ChunkWriter w;
  w.open(0x4D4D);
  w.open(0xB000);
  w.open(0xB002);
  body(w);
  w.close();
  w.close();
  w.close();
  return w.take();
}

TEST(ReaderKeyframer, KeyCountBeyondTheChunkKeepsTheKeysPresent) {
  // A position track claiming 2^31 keys holding one: the count is checked against the bytes
  // before anything is reserved; the one key is kept, with a warning.
  const auto bytes = inNode([](w3ds::ChunkWriter& w) {
    w.open(0xB020);
    w.u16(0), w.u32(0), w.u32(0), w.u32(0x80000000u);
    w3ds::writeKeyHeader(w, keyAt(4));
    w.vec3(glm::vec3(1, 2, 3));
    w.close();
  });
  const ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  const raw::KeyframerNode& n = r.file.kfdata->nodes.at(0);
  ASSERT_TRUE(n.position);
  EXPECT_EQ(n.position->key_count, 0x80000000u);
  ASSERT_EQ(n.position->keys.size(), 1u);
  EXPECT_EQ(n.position->keys[0].value, glm::vec3(1, 2, 3));
  EXPECT_LE(n.position->keys.capacity(), 1u);
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Warning, "POS_TRACK_TAG", "claims 2147483648 key(s)"))
      << test::allDiagnostics(r.diagnostics);
}

TEST(ReaderKeyframer, KeyCutShortIsAnErrorAndEarlierKeysStay) {
  const auto bytes = inNode([](w3ds::ChunkWriter& w) {
    w.open(0xB021);
    w.u16(0), w.u32(0), w.u32(0), w.u32(2);
    w3ds::writeKeyHeader(w, keyAt(0));
    w.f32(1.0f), w.vec3(glm::vec3(0, 0, 1));
    w3ds::writeKeyHeader(w, keyAt(10));
    w.f32(1.0f);  // the axis is missing
    w.close();
  });
  const ReadResult r = readBytes(bytes);
  const raw::KeyframerNode& n = r.file.kfdata->nodes.at(0);
  ASSERT_TRUE(n.rotation);
  EXPECT_EQ(n.rotation->keys.size(), 1u);
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "ROT_TRACK_TAG", "key 1 of 2 cut short"))
      << test::allDiagnostics(r.diagnostics);
}

TEST(ReaderKeyframer, NodeHeaderWithoutParentIsIgnored) {
  const auto bytes = inNode([](w3ds::ChunkWriter& w) {
    w.open(0xB010);
    w.str("Box01");
    w.u16(0);  // flags1 only
    w.close();
  });
  const ReadResult r = readBytes(bytes);
  EXPECT_FALSE(r.file.kfdata->nodes.at(0).header.has_value());
  EXPECT_TRUE(hasDiagnostic(r.diagnostics, Severity::Error, "NODE_HDR", "node header cut short"));
}

TEST(ReaderKeyframer, SkippedWhenNotAsked) {
  ReadOptions o;
  o.keyframer = false;
  const ReadResult r = readBytes(w3ds::write3ds(everyChunk()), o);
  EXPECT_FALSE(r.file.kfdata.has_value());
  EXPECT_FALSE(r.file.keyframer.has_value());
}

}  // namespace
}  // namespace p3ds
