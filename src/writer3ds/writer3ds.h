#pragma once
// A .3ds / .mli chunk writer: a nested chunk builder with length back-patching, helpers for the
// common leaf chunks, and writers for whole raw:: materials, meshes, lights, cameras and files.
//
// Contract:
//  - open(id) writes the 6-byte header with a placeholder length; close() back-patches the
//    length to the bytes written since (header included). Every open() needs one close()/
//    closeWithLength(); take() asserts nothing is left open.
//  - closeWithLength(n) and rawChunk(...) write any declared length, so malformed files
//    (length 0, 5, overrunning the parent or the file) can be built on purpose.
//  - Everything is little-endian. Strings are written with a trailing NUL unless asked not to.
//  - write3ds() writes only the fields that are present in the raw structures (std::optional
//    set, flags true, vectors non-empty), in the order 3ds Max writes them, so that
//    read3ds(write3ds(f)) gives back f (every raw field round-trips).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "reader/raw3ds.h"

namespace p3ds::w3ds {

class ChunkWriter {
 public:
  void open(uint16_t id);
  void close();
  void closeWithLength(uint32_t declared_length);
  size_t depth() const { return open_.size(); }

  // Payload bytes at the current position.
  void u8(uint8_t v) { put(&v, 1); }
  void u16(uint16_t v) { put(&v, 2); }
  void i16(int16_t v) { put(&v, 2); }
  void u32(uint32_t v) { put(&v, 4); }
  void i32(int32_t v) { put(&v, 4); }
  void f32(float v) { put(&v, 4); }
  void f64(double v) { put(&v, 8); }
  void vec3(const glm::vec3& v) { f32(v.x), f32(v.y), f32(v.z); }
  void str(const std::string& s, bool nul = true);
  void bytes(std::span<const uint8_t> b) { put(b.data(), b.size()); }

  // Whole leaf chunks.
  void chunk(uint16_t id, std::span<const uint8_t> payload);
  // A header with any declared length (it need not match the payload) followed by the payload.
  void rawChunk(uint16_t id, uint32_t declared_length, std::span<const uint8_t> payload = {});
  void flag(uint16_t id) { open(id), close(); }
  void stringChunk(uint16_t id, const std::string& s, bool nul = true) { open(id), str(s, nul), close(); }
  void u16Chunk(uint16_t id, uint16_t v) { open(id), u16(v), close(); }
  void i16Chunk(uint16_t id, int16_t v) { open(id), i16(v), close(); }
  void u32Chunk(uint16_t id, uint32_t v) { open(id), u32(v), close(); }
  void floatChunk(uint16_t id, float v) { open(id), f32(v), close(); }
  // Colour sub-chunks: COLOR_F / LIN_COLOR_F (floats), COLOR_24 / LIN_COLOR_24 (bytes).
  void colorF(const raw::RgbF& c, bool linear = false);
  void color24(const raw::Rgb8& c, bool linear = false);
  // A percentage chunk `id` holding one INT_PERCENTAGE / FLOAT_PERCENTAGE sub-chunk.
  void intPercent(uint16_t id, int16_t v) { open(id), i16Chunk(chunk::INT_PERCENTAGE, v), close(); }
  void floatPercent(uint16_t id, float v) { open(id), floatChunk(chunk::FLOAT_PERCENTAGE, v), close(); }
  void rgb8Chunk(uint16_t id, const raw::Rgb8& c) { open(id), u8(c[0]), u8(c[1]), u8(c[2]), close(); }

  size_t size() const { return out_.size(); }
  const std::vector<uint8_t>& data() const { return out_; }
  std::vector<uint8_t> take();
  // Overwrites 4 bytes at offset (e.g. to corrupt a length after the fact).
  void patchU32(size_t offset, uint32_t v);

 private:
  void put(const void* p, size_t n);
  std::vector<uint8_t> out_;
  std::vector<size_t> open_;  // header offsets of the open chunks
};

// Structures, each as one chunk with only its present fields.
void writeColorChunk(ChunkWriter& w, uint16_t id,
                     const raw::ColorChunk& c);  // COLOR_F, COLOR_24, LIN_COLOR_24, LIN_COLOR_F
void writePercent(ChunkWriter& w, uint16_t id, const raw::Percent& p);
void writeMapBlock(ChunkWriter& w, const raw::MapBlock& m);  // uses m.chunk_id
void writeMaterial(ChunkWriter& w, const raw::Material& m);  // MAT_ENTRY
void writeMesh(ChunkWriter& w, const raw::Mesh& m);          // N_TRI_OBJECT
void writeLight(ChunkWriter& w, const raw::Light& l);        // N_DIRECT_LIGHT
void writeCamera(ChunkWriter& w, const raw::Camera& c);      // N_CAMERA
void writeObject(ChunkWriter& w, const raw::Object& o);      // NAMED_OBJECT
// Keyframer pieces (raw_keyframer.h): a key header (the optional floats its flags name, 0 when
// absent), a node chunk (n.tag) with its present sub-chunks and tracks (key_count as stored,
// so a count that disagrees with the keys can be written on purpose), KFDATA's contents after
// KFHDR (KFSEG, KFCURTIME, the nodes).
void writeKeyHeader(ChunkWriter& w, const raw::KeyHeader& h);
void writeKeyframerNode(ChunkWriter& w, const raw::KeyframerNode& n);
void writeKeyframerContents(ChunkWriter& w, const raw::Keyframer& k);
// The whole file: M3DMAGIC (M3D_VERSION, MDATA{MESH_VERSION, MASTER_SCALE, AMBIENT_LIGHT,
// MAT_ENTRY…, NAMED_OBJECT…}, KFDATA{KFHDR, KFSEG, KFCURTIME, nodes…}) or, when root_id is
// MLIBMAGIC, MLIBMAGIC{MAT_ENTRY…}.
std::vector<uint8_t> write3ds(const raw::File& f);

// The chunk id of a map / mask slot (raw::kMapChunkIds, raw::kMaskChunkIds).
uint16_t mapChunkId(raw::MapSlot s);
uint16_t maskChunkId(raw::MapSlot s);

}  // namespace p3ds::w3ds
