#pragma once
// The bounds-checked chunk walk every decoder of the reader goes through (internal to reader/).
//
// A chunk is {uint16 id, uint32 length, payload}; docs/FORMAT_3DS.md states the readers' rules
// this code implements:
//  - every read goes through a Cursor bounded by the end of the chunk being decoded, and every
//    walk continues from start + length (clamped), never from where a field reader stopped;
//  - a length < 6 ends the parent (so a zero length cannot loop), a length past the parent is
//    clamped to it;
//  - counts are compared with the bytes present before any vector is sized;
//  - strings are std::string read up to NUL or the chunk end, so no length can overflow.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "core/diag.h"
#include "reader/byte_source.h"
#include "reader/raw3ds.h"

namespace p3ds::read3ds_detail {

inline constexpr uint32_t kHeader = 6;

// Arrays are copied as they are stored: the in-memory records must be the packed file records
// (and the host little-endian, as the file).
static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::vec2) == 8 && sizeof(raw::Face) == 8);
static_assert(std::endian::native == std::endian::little, "the reader assumes a little-endian host");

// A chunk as found by the walk: [start, end) with end already clamped to the parent.
struct Chunk {
  uint16_t id = 0;
  uint64_t start = 0;  // offset of the header
  uint64_t end = 0;    // one past the last byte (clamped)
  uint64_t payload() const { return start + kHeader; }
};

// Bounded little-endian reads over [pos, end). Every read checks the bytes left first; the bytes
// come from the ByteSource (memory, or the file on demand), which checks them again against the
// input's size.
class Cursor {
 public:
  Cursor(ByteSource& src, uint64_t pos, uint64_t end) : src_(&src), pos_(pos), end_(end) {}
  uint64_t pos() const { return pos_; }
  uint64_t end() const { return end_; }
  uint64_t left() const { return end_ > pos_ ? end_ - pos_ : 0; }

  template <class T>
  bool get(T& out) {
    if (left() < sizeof(T)) return false;
    const uint8_t* p = src_->at(pos_, sizeof(T));
    if (!p) return false;
    std::memcpy(&out, p, sizeof(T));  // files are little-endian, as is every target we build for
    pos_ += sizeof(T);
    return true;
  }
  bool u8(uint8_t& v) { return get(v); }
  bool u16(uint16_t& v) { return get(v); }
  bool i16(int16_t& v) { return get(v); }
  bool u32(uint32_t& v) { return get(v); }
  bool i32(int32_t& v) { return get(v); }
  bool f32(float& v) { return get(v); }
  bool vec3(glm::vec3& v) { return f32(v.x) && f32(v.y) && f32(v.z); }
  bool rgb8(raw::Rgb8& c) { return u8(c[0]) && u8(c[1]) && u8(c[2]); }
  bool rgbf(raw::RgbF& c) { return f32(c[0]) && f32(c[1]) && f32(c[2]); }
  // Up to NUL or the end; the NUL is consumed. Returns false only when no byte was left at all.
  // Scanned a window at a time, so a name at the start of a large chunk reads only its bytes.
  bool str(std::string& s) {
    s.clear();
    if (pos_ >= end_) return false;
    while (pos_ < end_) {
      const size_t n = static_cast<size_t>(std::min<uint64_t>(end_ - pos_, ByteSource::kWindow));
      const uint8_t* p = src_->at(pos_, n);
      if (!p) {
        pos_ = end_;
        break;
      }
      const void* nul = std::memchr(p, 0, n);
      const size_t len = nul ? static_cast<size_t>(static_cast<const uint8_t*>(nul) - p) : n;
      s.append(reinterpret_cast<const char*>(p), len);
      pos_ += len + (nul ? 1 : 0);
      if (nul) break;
    }
    return true;
  }
  void skip(uint64_t n) { pos_ = std::min(end_, pos_ + n); }
  // n packed little-endian records of sizeof(T) bytes into out (n already checked against left()).
  template <class T>
  void array(std::vector<T>& out, size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.resize(n);
    if (n == 0) return;
    if (!src_->copy(pos_, n * sizeof(T), out.data()))
      out.clear();  // only an I/O error (the source then failed)
    pos_ += n * sizeof(T);
  }

 private:
  ByteSource* src_;
  uint64_t pos_, end_;
};

// Reads a uint16 count and checks that count × entry bytes are present; returns how many
// entries can be read (the count, or fewer with ok = false when the chunk is too short).
size_t checkedCount(Cursor& cur, size_t entry, uint16_t& declared, bool& ok);

// The walk over one file's bytes: the path of chunks being decoded (for diagnostics and the
// depth bound) and the diagnostics themselves, bounded in number.
class Walker {
 public:
  Walker(ByteSource& bytes, Diagnostics& diag, unsigned max_depth)
      : b_(bytes), diag_(diag), max_depth_(max_depth) {}

  ByteSource& bytes() const { return b_; }
  Diagnostics& diagnostics() { return diag_; }

  // Diagnostics at an offset, with the current chunk path.
  void error(uint64_t off, std::string msg);
  void warn(uint64_t off, std::string msg);
  // Adds the count of diagnostics left out past the limit, if any.
  void finish();

  // Enters a chunk for the duration of a decode (path for diagnostics, depth bound).
  class Scope {
   public:
    Scope(Walker& w, uint16_t id) : w_(w) { w_.path_.push_back(id); }
    ~Scope() { w_.path_.pop_back(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Walker& w_;
  };

  // Walks the children in [begin, end) and calls f(child) for each, with the child on the path.
  // Enforces 6 <= length <= bytes left in the parent (shorter: error, stop; longer: warn, clamp).
  template <class F>
  void walk(uint64_t begin, uint64_t end, F&& f) {
    uint64_t pos = begin;
    while (pos < end) {
      const uint64_t left = end - pos;
      if (left < kHeader) {
        tooFewForAHeader(pos, left);
        return;
      }
      Cursor c(b_, pos, end);
      uint16_t id = 0;
      uint32_t len = 0;
      c.u16(id);
      c.u32(len);
      if (len < kHeader) {
        Scope s(*this, id);
        lengthTooShort(pos, len);
        return;
      }
      uint64_t cend = pos + len;
      if (len > left) {
        Scope s(*this, id);
        lengthPastParent(pos, len, end);
        cend = end;
      }
      {
        Scope s(*this, id);
        if (path_.size() > max_depth_) {
          tooDeep(pos);
        } else {
          f(Chunk{id, pos, cend});
        }
      }
      pos = cend;  // always continue from start + length, whatever f consumed
    }
  }

  Cursor payload(const Chunk& c) const { return Cursor(b_, c.payload(), c.end); }

  // A fixed-size leaf whose payload is shorter than needed.
  void shortPayload(const Chunk& c, size_t need);
  // A leaf of one fixed-size value; nullopt (with an error) when the payload is too short.
  template <class T>
  std::optional<T> leaf(const Chunk& c) {
    Cursor cur = payload(c);
    T v{};
    if (!cur.get(v)) {
      shortPayload(c, sizeof(T));
      return std::nullopt;
    }
    return v;
  }
  // Flag chunks have no payload (length 6); extra bytes are harmless, noted.
  void flagPayload(const Chunk& c);
  // A NUL-terminated string filling at most the chunk's payload.
  std::string stringPayload(const Chunk& c) const {
    Cursor cur = payload(c);
    std::string s;
    cur.str(s);
    return s;
  }

 private:
  ByteSource& b_;
  Diagnostics& diag_;
  unsigned max_depth_;
  std::vector<uint16_t> path_;  // ids of the chunks being decoded, root first
  size_t suppressed_ = 0;

  std::string where() const;
  bool room();
  void tooFewForAHeader(uint64_t pos, uint64_t left);
  void lengthTooShort(uint64_t pos, uint32_t len);
  void lengthPastParent(uint64_t pos, uint32_t len, uint64_t end);
  void tooDeep(uint64_t pos);
};

}  // namespace p3ds::read3ds_detail
