// The .3ds / .mli reader.
//
// Layout and ids: Autodesk 3DS File Toolkit R3 (3DSFTK.H) and lib3ds 2.0, summarised in
// ../shared/reference/3ds_format.md §1. Robustness rules: SPEC §3 and 3ds_format.md §4.2–§4.3,
// which record what the peer readers get wrong (lib3ds and three.js hang on a zero length,
// lib3ds overruns fixed 64-byte name buffers, Assimp rejects trailing bytes and drops every
// payload-less flag chunk). The design that avoids all of them:
//  - every read goes through a Cursor bounded by the end of the chunk being decoded, and every
//    walk continues from start + length (clamped), never from where a field reader stopped;
//  - a length < 6 ends the parent (so a zero length cannot loop), a length past the parent is
//    clamped to it;
//  - counts are compared with the bytes present before any vector is sized;
//  - strings are std::string read up to NUL or the chunk end, so no length can overflow.
#include "reader/reader.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <type_traits>

#include "core/file.h"

namespace p3ds {

namespace raw {

std::optional<RgbF> ColorChunk::resolved() const {
  // Autodesk's readers (FTK R3, 3ds Max's 3DS importer) let a linear chunk win over a display
  // one whatever the order (3ds_format.md §1.3); within a kind we prefer float (more precise).
  auto from8 = [](const Rgb8& c) {
    return RgbF{static_cast<float>(c[0]) / 255.0f, static_cast<float>(c[1]) / 255.0f, static_cast<float>(c[2]) / 255.0f};
  };
  if (lin_color_f) return *lin_color_f;
  if (lin_color_24) return from8(*lin_color_24);
  if (color_f) return *color_f;
  if (color_24) return from8(*color_24);
  return std::nullopt;
}

}  // namespace raw

namespace {

constexpr uint16_t M3DMAGIC = 0x4D4D, MLIBMAGIC = 0x3DAA, M3D_VERSION = 0x0002, MDATA = 0x3D3D,
                   MESH_VERSION = 0x3D3E, MASTER_SCALE = 0x0100, AMBIENT_LIGHT = 0x2100,
                   COLOR_F = 0x0010, COLOR_24 = 0x0011, LIN_COLOR_24 = 0x0012, LIN_COLOR_F = 0x0013,
                   INT_PERCENTAGE = 0x0030, FLOAT_PERCENTAGE = 0x0031, MAT_ENTRY = 0xAFFF,
                   NAMED_OBJECT = 0x4000, N_TRI_OBJECT = 0x4100, POINT_ARRAY = 0x4110,
                   POINT_FLAG_ARRAY = 0x4111, FACE_ARRAY = 0x4120, MSH_MAT_GROUP = 0x4130,
                   TEX_VERTS = 0x4140, SMOOTH_GROUP = 0x4150, MESH_MATRIX = 0x4160, MESH_COLOR = 0x4165,
                   MSH_BOXMAP = 0x4190, N_DIRECT_LIGHT = 0x4600, DL_SPOTLIGHT = 0x4610, DL_OFF = 0x4620,
                   DL_ATTENUATE = 0x4625, DL_INNER_RANGE = 0x4659, DL_OUTER_RANGE = 0x465A,
                   DL_MULTIPLIER = 0x465B, N_CAMERA = 0x4700, CAM_RANGES = 0x4720, KFDATA = 0xB000,
                   KFHDR = 0xB00A;

constexpr uint32_t kHeader = 6;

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

// Bounded little-endian reads over [pos, end). Every read checks the bytes left first.
class Cursor {
 public:
  Cursor(std::span<const uint8_t> bytes, uint64_t pos, uint64_t end) : b_(bytes), pos_(pos), end_(end) {}
  uint64_t pos() const { return pos_; }
  uint64_t end() const { return end_; }
  uint64_t left() const { return end_ > pos_ ? end_ - pos_ : 0; }

  template <class T>
  bool get(T& out) {
    if (left() < sizeof(T)) return false;
    std::memcpy(&out, b_.data() + pos_, sizeof(T));  // files are little-endian, as is every target we build for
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
  bool str(std::string& s) {
    if (pos_ >= end_) {
      s.clear();
      return false;
    }
    const uint8_t* p = b_.data() + pos_;
    const size_t n = static_cast<size_t>(end_ - pos_);
    const void* nul = std::memchr(p, 0, n);
    const size_t len = nul ? static_cast<size_t>(static_cast<const uint8_t*>(nul) - p) : n;
    s.assign(reinterpret_cast<const char*>(p), len);
    pos_ += len + (nul ? 1 : 0);
    return true;
  }
  void skip(uint64_t n) { pos_ = std::min(end_, pos_ + n); }
  // n packed little-endian records of sizeof(T) bytes into out (n already checked against left()).
  template <class T>
  void array(std::vector<T>& out, size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.resize(n);
    if (n == 0) return;
    std::memcpy(out.data(), b_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }

 private:
  std::span<const uint8_t> b_;
  uint64_t pos_, end_;
};

class Reader {
 public:
  Reader(std::span<const uint8_t> bytes, ReadResult& out, const ReadOptions& opt)
      : b_(bytes), out_(out), diag_(out.diagnostics), opt_(opt) {}

  void run();

 private:
  std::span<const uint8_t> b_;
  ReadResult& out_;
  Diagnostics& diag_;
  const ReadOptions& opt_;
  std::vector<uint16_t> path_;  // ids of the chunks being decoded, root first

  // --- diagnostics -------------------------------------------------------------------------
  std::string where() const {
    std::string w;
    for (size_t i = 0; i < path_.size(); ++i) {
      if (i) w += '/';
      w += chunkName(path_[i]);
    }
    return w;
  }
  // A hostile file can hold one problem every 6 bytes; past kMaxDiagnostics only a count is kept
  // so that memory stays bounded (the first problems are the informative ones).
  static constexpr size_t kMaxDiagnostics = 1000;
  size_t suppressed_ = 0;
  bool room() {
    if (diag_.items().size() < kMaxDiagnostics) return true;
    ++suppressed_;
    return false;
  }
  void error(uint64_t off, std::string msg) {
    if (room()) diag_.errorAt(off, where(), std::move(msg));
  }
  void warn(uint64_t off, std::string msg) {
    if (room()) diag_.warnAt(off, where(), std::move(msg));
  }

 public:
  void finish() {
    if (suppressed_) diag_.warn("", std::to_string(suppressed_) + " further diagnostic(s) not listed (limit " + std::to_string(kMaxDiagnostics) + ")");
  }

 private:

  // Enters a chunk for the duration of a decode (path for diagnostics, depth bound).
  struct Scope {
    Reader& r;
    Scope(Reader& reader, uint16_t id) : r(reader) { r.path_.push_back(id); }
    ~Scope() { r.path_.pop_back(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
  };

  // Walks the children in [begin, end) and calls f(child) for each, with the child on the path.
  // Enforces 6 <= length <= bytes left in the parent (shorter: error, stop; longer: warn, clamp).
  template <class F>
  void walk(uint64_t begin, uint64_t end, F&& f) {
    uint64_t pos = begin;
    while (pos < end) {
      const uint64_t left = end - pos;
      if (left < kHeader) {
        warn(pos, std::to_string(left) + " byte(s) left before the end of the parent, too few for a chunk header; ignored");
        return;
      }
      Cursor c(b_, pos, end);
      uint16_t id = 0;
      uint32_t len = 0;
      c.u16(id);
      c.u32(len);
      if (len < kHeader) {
        Scope s(*this, id);
        error(pos, "chunk length " + std::to_string(len) + " is less than 6; rest of the parent skipped");
        return;
      }
      uint64_t cend = pos + len;
      if (len > left) {
        Scope s(*this, id);
        warn(pos, "chunk length " + std::to_string(len) + " exceeds parent end " + hexOffset(end) + "; clamped");
        cend = end;
      }
      {
        Scope s(*this, id);
        if (path_.size() > opt_.max_depth) {
          error(pos, "chunk nesting deeper than " + std::to_string(opt_.max_depth) + "; skipped");
        } else {
          f(Chunk{id, pos, cend});
        }
      }
      pos = cend;  // always continue from start + length, whatever f consumed
    }
  }

  Cursor payload(const Chunk& c) const { return Cursor(b_, c.payload(), c.end); }

  // A fixed-size leaf whose payload is shorter than needed.
  void shortPayload(const Chunk& c, size_t need) {
    error(c.start, "payload of " + std::to_string(c.end - c.payload()) + " byte(s), need " + std::to_string(need) + "; ignored");
  }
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
  void flagPayload(const Chunk& c) {
    // Flag chunks have no payload (length 6); extra bytes are harmless, noted once.
    if (c.end > c.payload()) warn(c.start, "flag chunk carries " + std::to_string(c.end - c.payload()) + " unexpected byte(s); flag set");
  }

  // --- sub-decoders ------------------------------------------------------------------------
  void root(const Chunk& c);
  void mdata(const Chunk& c);
  void mdataChild(const Chunk& c);
  raw::ColorChunk color(const Chunk& c);
  bool colorSub(const Chunk& c, raw::ColorChunk& col);
  std::optional<raw::Percent> percent(const Chunk& c);
  bool percentSub(const Chunk& c, std::optional<raw::Percent>& p);
  raw::Material material(const Chunk& c);
  raw::MapBlock mapBlock(const Chunk& c);
  void namedObject(const Chunk& c);
  raw::Mesh mesh(const Chunk& c);
  void faceArray(const Chunk& c, raw::Mesh& m);
  raw::Light light(const Chunk& c);
  raw::Camera camera(const Chunk& c);
  void kfdata(const Chunk& c);
  void finishMesh(const Chunk& c, raw::Mesh& m);
};

// Maps and masks, indexed like raw::MapSlot.
constexpr uint16_t kMapIds[raw::kMapSlotCount] = {0xA200, 0xA33A, 0xA210, 0xA230, 0xA204, 0xA33C, 0xA33D, 0xA220};
constexpr uint16_t kMaskIds[raw::kMapSlotCount] = {0xA33E, 0xA340, 0xA342, 0xA344, 0xA348, 0xA346, 0xA34A, 0xA34C};

void Reader::run() {
  raw::File& f = out_.file;
  f.size = b_.size();
  if (b_.empty()) {
    diag_.error("", "empty file (0 bytes), not a 3DS file");
    return;
  }
  if (b_.size() < kHeader) {
    diag_.error("", "file of " + std::to_string(b_.size()) + " byte(s) is too short for a 3DS chunk header, not a 3DS file");
    return;
  }
  Cursor c(b_, 0, b_.size());
  uint16_t id = 0;
  uint32_t len = 0;
  c.u16(id);
  c.u32(len);
  if (id != M3DMAGIC && id != MLIBMAGIC) {
    diag_.errorAt(0, "", "first chunk is " + chunkName(id) + ", not M3DMAGIC (0x4D4D) or MLIBMAGIC (0x3DAA): not a 3DS file");
    return;
  }
  out_.ok = true;
  f.root_id = id;
  Scope s(*this, id);
  if (len < kHeader) {
    error(0, "root chunk length " + std::to_string(len) + " is less than 6; nothing read");
    return;
  }
  uint64_t end = len;
  if (end > b_.size()) {
    warn(0, "root chunk length " + std::to_string(len) + " exceeds the file size " + std::to_string(b_.size()) + "; clamped (file truncated?)");
    end = b_.size();
  }
  // Trailing bytes after the root are ignored (Assimp fails whole files over them, §4.3).
  root(Chunk{id, 0, end});
}

void Reader::root(const Chunk& rc) {
  raw::File& f = out_.file;
  walk(rc.payload(), rc.end, [&](const Chunk& c) {
    switch (c.id) {
      case M3D_VERSION:
        if (auto v = leaf<uint32_t>(c)) f.m3d_version = *v;
        break;
      case MDATA: mdata(c); break;
      case KFDATA:
        if (opt_.keyframer) kfdata(c);
        break;
      case MAT_ENTRY:  // .mli: materials directly under the root
        if (opt_.materials) f.materials.push_back(material(c));
        break;
      default:
        // Tolerate MDATA's children directly under the root (harmless, unknown ones are skipped).
        mdataChild(c);
        break;
    }
  });
}

void Reader::mdata(const Chunk& mc) {
  walk(mc.payload(), mc.end, [&](const Chunk& c) { mdataChild(c); });
}

void Reader::mdataChild(const Chunk& c) {
  raw::File& f = out_.file;
    switch (c.id) {
      case MESH_VERSION:
        if (auto v = leaf<uint32_t>(c)) f.mesh_version = *v;
        break;
      case MASTER_SCALE:
        if (auto v = leaf<float>(c)) f.master_scale = *v;
        break;
      case AMBIENT_LIGHT: f.ambient_light = color(c); break;
      case MAT_ENTRY:
        if (opt_.materials) f.materials.push_back(material(c));
        break;
      case NAMED_OBJECT:
        if (opt_.meshes || opt_.lights || opt_.cameras) namedObject(c);
        break;
      default: break;  // views, backgrounds, fog, shadows, ...: skipped by length
    }
}

bool Reader::colorSub(const Chunk& c, raw::ColorChunk& col) {
  Cursor cur = payload(c);
  switch (c.id) {
    case COLOR_F:
    case LIN_COLOR_F: {
      raw::RgbF v{};
      if (!cur.rgbf(v)) {
        shortPayload(c, 12);
        return true;
      }
      (c.id == COLOR_F ? col.color_f : col.lin_color_f) = v;
      return true;
    }
    case COLOR_24:
    case LIN_COLOR_24: {
      raw::Rgb8 v{};
      if (!cur.rgb8(v)) {
        shortPayload(c, 3);
        return true;
      }
      (c.id == COLOR_24 ? col.color_24 : col.lin_color_24) = v;
      return true;
    }
    default: return false;
  }
}

raw::ColorChunk Reader::color(const Chunk& cc) {
  raw::ColorChunk col;
  walk(cc.payload(), cc.end, [&](const Chunk& c) { colorSub(c, col); });
  if (col.empty()) warn(cc.start, "colour chunk without a colour sub-chunk");
  return col;
}

bool Reader::percentSub(const Chunk& c, std::optional<raw::Percent>& p) {
  if (c.id == INT_PERCENTAGE) {
    if (auto v = leaf<int16_t>(c)) {
      raw::Percent q;
      q.kind = raw::Percent::Kind::Int;
      q.int_value = *v;
      p = q;
    }
    return true;
  }
  if (c.id == FLOAT_PERCENTAGE) {
    // A fraction 0..1 (FTK ReadPercentageChunk3ds, MAXIMP); lib3ds ignores this kind (§1.4).
    if (auto v = leaf<float>(c)) {
      raw::Percent q;
      q.kind = raw::Percent::Kind::Float;
      q.float_value = *v;
      p = q;
    }
    return true;
  }
  return false;
}

std::optional<raw::Percent> Reader::percent(const Chunk& pc) {
  std::optional<raw::Percent> p;
  walk(pc.payload(), pc.end, [&](const Chunk& c) { percentSub(c, p); });
  if (!p) warn(pc.start, "percentage chunk without an INT_PERCENTAGE or FLOAT_PERCENTAGE sub-chunk");
  return p;
}

raw::MapBlock Reader::mapBlock(const Chunk& mc) {
  raw::MapBlock m;
  m.chunk_id = mc.id;
  m.offset = mc.start;
  walk(mc.payload(), mc.end, [&](const Chunk& c) {
    if (percentSub(c, m.amount)) return;
    switch (c.id) {
      case 0xA300: {  // MAT_MAPNAME
        Cursor cur = payload(c);
        std::string s;
        cur.str(s);
        m.file = std::move(s);
        break;
      }
      case 0xA351:
        if (auto v = leaf<uint16_t>(c)) m.tiling = *v;
        break;
      case 0xA350:
        if (auto v = leaf<uint16_t>(c)) m.tiling_old = *v;
        break;
      case 0xA353:
        if (auto v = leaf<float>(c)) m.blur = *v;
        break;
      case 0xA352:
        if (auto v = leaf<float>(c)) m.blur_old = *v;
        break;
      case 0xA354:
        if (auto v = leaf<float>(c)) m.u_scale = *v;
        break;
      case 0xA356:
        if (auto v = leaf<float>(c)) m.v_scale = *v;
        break;
      case 0xA358:
        if (auto v = leaf<float>(c)) m.u_offset = *v;
        break;
      case 0xA35A:
        if (auto v = leaf<float>(c)) m.v_offset = *v;
        break;
      case 0xA35C:
        if (auto v = leaf<float>(c)) m.rotation_deg = *v;
        break;
      case 0xA360:
      case 0xA362:
      case 0xA364:
      case 0xA366:
      case 0xA368: {
        Cursor cur = payload(c);
        raw::Rgb8 v{};
        if (!cur.rgb8(v)) {
          shortPayload(c, 3);
          break;
        }
        (c.id == 0xA360   ? m.col1
         : c.id == 0xA362 ? m.col2
         : c.id == 0xA364 ? m.rcol
         : c.id == 0xA366 ? m.gcol
                          : m.bcol) = v;
        break;
      }
      case 0xA252:  // MAT_BUMP_PERCENT: raw int16 (FTK, MAXIMP)
        if (auto v = leaf<int16_t>(c)) m.bump_percent = *v;
        break;
      default: break;
    }
  });
  return m;
}

raw::Material Reader::material(const Chunk& mc) {
  raw::Material m;
  m.offset = mc.start;
  walk(mc.payload(), mc.end, [&](const Chunk& c) {
    switch (c.id) {
      case 0xA000: {  // MAT_NAME
        Cursor cur = payload(c);
        std::string s;
        cur.str(s);
        m.name = std::move(s);
        return;
      }
      case 0xA010: m.ambient = color(c); return;
      case 0xA020: m.diffuse = color(c); return;
      case 0xA030: m.specular = color(c); return;
      case 0xA040: m.shininess = percent(c); return;
      case 0xA041: m.shin2pct = percent(c); return;
      case 0xA042: m.shin3pct = percent(c); return;
      case 0xA050: m.transparency = percent(c); return;
      case 0xA052: m.xpfall = percent(c); return;
      case 0xA053: m.refblur = percent(c); return;
      case 0xA084: m.self_ilpct = percent(c); return;
      case 0xA087:
        if (auto v = leaf<float>(c)) m.wire_size = *v;
        return;
      case 0xA100:
        if (auto v = leaf<int16_t>(c)) m.shading = *v;
        return;
      case 0xA310: {  // MAT_ACUBIC
        Cursor cur = payload(c);
        raw::Acubic a;
        if (cur.get(a.shade) && cur.get(a.antialias) && cur.i16(a.flags) && cur.i32(a.map_size) && cur.i32(a.nth_frame)) m.acubic = a;
        else shortPayload(c, 12);
        return;
      }
      default: break;
    }
    bool* flag = nullptr;
    switch (c.id) {
      case 0xA080: flag = &m.self_illum; break;
      case 0xA081: flag = &m.two_side; break;
      case 0xA082: flag = &m.decal; break;
      case 0xA083: flag = &m.additive; break;
      case 0xA085: flag = &m.wire; break;
      case 0xA086: flag = &m.supersample; break;
      case 0xA088: flag = &m.facemap; break;
      case 0xA08A: flag = &m.xpfallin; break;
      case 0xA08C: flag = &m.phongsoft; break;
      case 0xA08E: flag = &m.wireabs; break;
      case 0xA240: flag = &m.use_xpfall; break;
      case 0xA250: flag = &m.use_refblur; break;
      default: break;
    }
    if (flag) {
      // Header-only chunks are valid flags (Assimp drops them all, §2.2).
      flagPayload(c);
      *flag = true;
      return;
    }
    for (size_t i = 0; i < raw::kMapSlotCount; ++i) {
      if (c.id == kMapIds[i]) {
        m.maps[i] = mapBlock(c);
        return;
      }
      if (c.id == kMaskIds[i]) {
        m.masks[i] = mapBlock(c);
        return;
      }
    }
    // Unknown (SXP data, XDATA 0x8000-0x80FF, ...): skipped by length.
  });
  return m;
}

void Reader::namedObject(const Chunk& oc) {
  raw::Object o;
  o.offset = oc.start;
  Cursor cur = payload(oc);
  if (!cur.str(o.name)) error(oc.start, "object without a name");
  walk(cur.pos(), oc.end, [&](const Chunk& c) {
    if (c.id >= 0x4010 && c.id <= 0x4017) {
      o.flags |= 1u << (c.id - 0x4010);
      return;
    }
    switch (c.id) {
      case N_TRI_OBJECT:
        if (opt_.meshes) o.mesh = mesh(c);
        break;
      case N_DIRECT_LIGHT:
        if (opt_.lights) o.light = light(c);
        break;
      case N_CAMERA:
        if (opt_.cameras) o.camera = camera(c);
        break;
      default: break;
    }
  });
  out_.file.objects.push_back(std::move(o));
}

// Reads a uint16 count and checks that count × entry bytes are present; returns how many
// entries can be read (the count, or fewer with an error when the chunk is too short).
static size_t checkedCount(Cursor& cur, size_t entry, uint16_t& declared, bool& ok) {
  declared = 0;
  ok = cur.u16(declared);
  if (!ok) return 0;
  const uint64_t avail = cur.left() / entry;
  if (declared > avail) {
    ok = false;
    return static_cast<size_t>(avail);
  }
  return declared;
}

raw::Mesh Reader::mesh(const Chunk& mc) {
  raw::Mesh m;
  walk(mc.payload(), mc.end, [&](const Chunk& c) {
    Cursor cur = payload(c);
    switch (c.id) {
      case POINT_ARRAY: {
        uint16_t n = 0;
        bool ok = false;
        const size_t k = checkedCount(cur, 12, n, ok);
        if (!ok) error(c.start, "point count " + std::to_string(n) + " needs " + std::to_string(size_t{n} * 12) + " bytes, chunk holds " + std::to_string(cur.left()) + "; read " + std::to_string(k));
        cur.array(m.points, k);
        break;
      }
      case POINT_FLAG_ARRAY: {
        uint16_t n = 0;
        bool ok = false;
        const size_t k = checkedCount(cur, 2, n, ok);
        if (!ok) error(c.start, "point flag count " + std::to_string(n) + " exceeds the bytes present; read " + std::to_string(k));
        cur.array(m.point_flags, k);
        break;
      }
      case TEX_VERTS: {
        uint16_t n = 0;
        bool ok = false;
        const size_t k = checkedCount(cur, 8, n, ok);
        if (!ok) error(c.start, "UV count " + std::to_string(n) + " exceeds the bytes present; read " + std::to_string(k));
        cur.array(m.uvs, k);
        break;
      }
      case FACE_ARRAY: faceArray(c, m); break;
      case MESH_MATRIX: {
        std::array<float, 12> mat{};
        bool ok = true;
        for (auto& x : mat) ok = ok && cur.f32(x);
        if (ok) m.matrix = mat;
        else shortPayload(c, 48);
        break;
      }
      case MESH_COLOR:
        if (auto v = leaf<uint8_t>(c)) m.color = *v;
        break;
      default: break;
    }
  });
  finishMesh(mc, m);
  return m;
}

void Reader::faceArray(const Chunk& fc, raw::Mesh& m) {
  Cursor cur = payload(fc);
  uint16_t n = 0;
  bool ok = false;
  const size_t k = checkedCount(cur, 8, n, ok);
  if (!ok) error(fc.start, "face count " + std::to_string(n) + " needs " + std::to_string(size_t{n} * 8) + " bytes, chunk holds " + std::to_string(cur.left()) + "; read " + std::to_string(k));
  cur.array(m.faces, k);
  // A repeated FACE_ARRAY replaces the faces and everything that refers to them.
  m.groups.clear();
  m.smoothing.clear();
  m.boxmap.clear();
  const size_t nfaces = m.faces.size();
  walk(cur.pos(), fc.end, [&](const Chunk& c) {
    Cursor sc = payload(c);
    switch (c.id) {
      case MSH_MAT_GROUP: {
        raw::MaterialGroup g;
        sc.str(g.material);
        uint16_t gn = 0;
        bool gok = false;
        const size_t gk = checkedCount(sc, 2, gn, gok);
        if (!gok) error(c.start, "group face count " + std::to_string(gn) + " exceeds the bytes present; read " + std::to_string(gk));
        sc.array(g.faces, gk);
        const auto kept_end = std::remove_if(g.faces.begin(), g.faces.end(), [nfaces](uint16_t fi) { return fi >= nfaces; });
        const auto bad = static_cast<size_t>(g.faces.end() - kept_end);
        g.faces.erase(kept_end, g.faces.end());
        if (bad) error(c.start, std::to_string(bad) + " face index(es) of group \"" + g.material + "\" out of range (" + std::to_string(nfaces) + " faces); dropped");
        m.groups.push_back(std::move(g));
        break;
      }
      case SMOOTH_GROUP: {
        if (sc.left() / 4 < nfaces) {
          error(c.start, "smoothing groups for " + std::to_string(sc.left() / 4) + " face(s), mesh has " + std::to_string(nfaces) + "; ignored");
          break;
        }
        sc.array(m.smoothing, nfaces);
        break;
      }
      case MSH_BOXMAP: {
        m.boxmap.clear();
        for (int i = 0; i < 6; ++i) {
          std::string s;
          if (!sc.str(s)) break;
          m.boxmap.push_back(std::move(s));
        }
        if (m.boxmap.size() != 6) warn(c.start, "box map with " + std::to_string(m.boxmap.size()) + " name(s) instead of 6");
        break;
      }
      default: break;
    }
  });
}

// Cross-chunk checks once the whole N_TRI_OBJECT is known (its children come in any order).
void Reader::finishMesh(const Chunk& mc, raw::Mesh& m) {
  const size_t np = m.points.size();
  if (!m.uvs.empty() && m.uvs.size() != np) {
    warn(mc.start, std::to_string(m.uvs.size()) + " UV(s) for " + std::to_string(np) + " point(s); " +
                       (m.uvs.size() > np ? "extra ones dropped" : "UVs dropped"));
    if (m.uvs.size() > np) m.uvs.resize(np);
    else m.uvs.clear();
  }
  // Drop faces whose indices are out of range, renumbering the groups and smoothing groups.
  const bool all_valid = std::all_of(m.faces.begin(), m.faces.end(), [np](const raw::Face& f) { return f.a < np && f.b < np && f.c < np; });
  if (all_valid) return;
  std::vector<int64_t> remap(m.faces.size(), -1);
  size_t kept = 0;
  for (size_t i = 0; i < m.faces.size(); ++i) {
    const raw::Face& f = m.faces[i];
    if (f.a < np && f.b < np && f.c < np) {
      remap[i] = static_cast<int64_t>(kept);
      m.faces[kept] = f;
      if (!m.smoothing.empty()) m.smoothing[kept] = m.smoothing[i];
      ++kept;
    }
  }
  if (kept != m.faces.size()) {
    error(mc.start, std::to_string(m.faces.size() - kept) + " face(s) with a point index out of range (" + std::to_string(np) + " points); dropped");
    m.faces.resize(kept);
    if (!m.smoothing.empty()) m.smoothing.resize(kept);
    for (auto& g : m.groups) {
      std::vector<uint16_t> nf;
      nf.reserve(g.faces.size());
      for (uint16_t fi : g.faces)
        if (remap[fi] >= 0) nf.push_back(static_cast<uint16_t>(remap[fi]));
      g.faces = std::move(nf);
    }
  }
}

raw::Light Reader::light(const Chunk& lc) {
  raw::Light l;
  Cursor cur = payload(lc);
  if (!cur.vec3(l.position)) {
    shortPayload(lc, 12);
    return l;
  }
  walk(cur.pos(), lc.end, [&](const Chunk& c) {
    raw::ColorChunk col = l.color.value_or(raw::ColorChunk{});
    if (colorSub(c, col)) {
      l.color = col;
      return;
    }
    switch (c.id) {
      case DL_SPOTLIGHT: {
        Cursor sc = payload(c);
        raw::Light::Spot s;
        if (sc.vec3(s.target) && sc.f32(s.hotspot_deg) && sc.f32(s.falloff_deg)) l.spot = s;
        else shortPayload(c, 20);
        break;  // its sub-chunks (shadows, roll, ...) are not needed
      }
      case DL_OFF:
        flagPayload(c);
        l.off = true;
        break;
      case DL_ATTENUATE:
        flagPayload(c);
        l.attenuate = true;
        break;
      case DL_MULTIPLIER:
        if (auto v = leaf<float>(c)) l.multiplier = *v;
        break;
      case DL_INNER_RANGE:
        if (auto v = leaf<float>(c)) l.attenuation_inner = *v;
        break;
      case DL_OUTER_RANGE:
        if (auto v = leaf<float>(c)) l.attenuation_outer = *v;
        break;
      default: break;
    }
  });
  return l;
}

raw::Camera Reader::camera(const Chunk& cc) {
  raw::Camera k;
  Cursor cur = payload(cc);
  if (!(cur.vec3(k.position) && cur.vec3(k.target) && cur.f32(k.roll_deg) && cur.f32(k.lens_mm))) {
    shortPayload(cc, 32);
    return k;
  }
  walk(cur.pos(), cc.end, [&](const Chunk& c) {
    if (c.id == CAM_RANGES) {
      Cursor rc = payload(c);
      float n = 0, f = 0;
      if (rc.f32(n) && rc.f32(f)) k.near_range = n, k.far_range = f;
      else shortPayload(c, 8);
    }
  });
  return k;
}

void Reader::kfdata(const Chunk& kc) {
  walk(kc.payload(), kc.end, [&](const Chunk& c) {
    if (c.id != KFHDR) return;  // node tracks are not decoded
    Cursor cur = payload(c);
    raw::KeyframerHeader h;
    if (!cur.i16(h.revision)) {
      shortPayload(c, 2);
      return;
    }
    cur.str(h.name);
    if (!cur.i32(h.animation_length)) warn(c.start, "keyframer header without an animation length");
    out_.file.keyframer = h;
  });
}

}  // namespace

ReadResult read3ds(std::span<const uint8_t> bytes, const std::string& filename, const ReadOptions& options) {
  ReadResult r;
  r.diagnostics = Diagnostics(filename);
  Reader reader(bytes, r, options);
  reader.run();
  reader.finish();
  return r;
}

ReadResult read3dsFile(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string name = path.string();
  std::vector<uint8_t> bytes;
  const FileStatus s = readWholeFile(path, bytes);
  if (s.ok()) return read3ds(bytes, name, options);
  ReadResult r;
  r.diagnostics = Diagnostics(name);
  std::error_code ec;
  switch (s.kind) {
    case FileStatus::Kind::IsDirectory:
      r.diagnostics.error("", "is a directory, not a 3DS file");
      break;
    case FileStatus::Kind::NoSuchFile:
    case FileStatus::Kind::CannotOpen:
      // A path through a regular file (ENOTDIR) or a dangling link is as absent as ENOENT.
      r.diagnostics.error("", s.kind == FileStatus::Kind::CannotOpen && std::filesystem::exists(path, ec)
                                  ? "cannot open the file for reading"
                                  : "no such file");
      break;
    case FileStatus::Kind::Ok:
    case FileStatus::Kind::TooLarge:
    case FileStatus::Kind::ReadFailed:
      r.diagnostics.error("", "read error");
      break;
  }
  return r;
}

}  // namespace p3ds
