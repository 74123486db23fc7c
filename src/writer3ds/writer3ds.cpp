// .3ds chunk writer. Chunk layout and ids: ../shared/reference/3ds_format.md §1 (FTK 3DSFTK.H,
// lib3ds). The order of sub-chunks follows what 3ds Max writes (§4.1); readers must not depend
// on it, and the reader's tests write other orders on purpose.
#include "writer3ds/writer3ds.h"

#include <cassert>
#include <cstring>
#include <limits>

namespace p3ds::w3ds {

void ChunkWriter::put(const void* p, size_t n) {
  if (n == 0) return;
  const auto* b = static_cast<const uint8_t*>(p);
  out_.insert(out_.end(), b, b + n);
}

void ChunkWriter::open(uint16_t id) {
  open_.push_back(out_.size());
  u16(id);
  u32(0);  // back-patched by close()
}

void ChunkWriter::close() {
  assert(!open_.empty());
  const size_t start = open_.back();
  const size_t len = out_.size() - start;
  assert(len <= std::numeric_limits<uint32_t>::max());
  closeWithLength(static_cast<uint32_t>(len));
}

void ChunkWriter::closeWithLength(uint32_t declared_length) {
  assert(!open_.empty());
  const size_t start = open_.back();
  open_.pop_back();
  patchU32(start + 2, declared_length);
}

void ChunkWriter::patchU32(size_t offset, uint32_t v) {
  assert(offset + 4 <= out_.size());
  std::memcpy(out_.data() + offset, &v, 4);
}

void ChunkWriter::str(const std::string& s, bool nul) {
  put(s.data(), s.size());
  if (nul) u8(0);
}

void ChunkWriter::chunk(uint16_t id, std::span<const uint8_t> payload) {
  open(id);
  bytes(payload);
  close();
}

void ChunkWriter::rawChunk(uint16_t id, uint32_t declared_length, std::span<const uint8_t> payload) {
  u16(id);
  u32(declared_length);
  bytes(payload);
}

void ChunkWriter::colorF(const raw::RgbF& c, bool linear) {
  open(linear ? 0x0013 : 0x0010);
  f32(c[0]), f32(c[1]), f32(c[2]);
  close();
}

void ChunkWriter::color24(const raw::Rgb8& c, bool linear) {
  open(linear ? 0x0012 : 0x0011);
  u8(c[0]), u8(c[1]), u8(c[2]);
  close();
}

std::vector<uint8_t> ChunkWriter::take() {
  assert(open_.empty());
  std::vector<uint8_t> r = std::move(out_);
  out_.clear();
  return r;
}

namespace {
constexpr uint16_t kMapIds[raw::kMapSlotCount] = {0xA200, 0xA33A, 0xA210, 0xA230, 0xA204, 0xA33C, 0xA33D, 0xA220};
constexpr uint16_t kMaskIds[raw::kMapSlotCount] = {0xA33E, 0xA340, 0xA342, 0xA344, 0xA348, 0xA346, 0xA34A, 0xA34C};
}  // namespace

uint16_t mapChunkId(raw::MapSlot s) { return kMapIds[static_cast<size_t>(s)]; }
uint16_t maskChunkId(raw::MapSlot s) { return kMaskIds[static_cast<size_t>(s)]; }

void writeColorChunk(ChunkWriter& w, uint16_t id, const raw::ColorChunk& c) {
  w.open(id);
  if (c.color_f) w.colorF(*c.color_f);
  if (c.color_24) w.color24(*c.color_24);
  if (c.lin_color_24) w.color24(*c.lin_color_24, true);
  if (c.lin_color_f) w.colorF(*c.lin_color_f, true);
  w.close();
}

void writePercent(ChunkWriter& w, uint16_t id, const raw::Percent& p) {
  if (p.kind == raw::Percent::Kind::Int) w.intPercent(id, p.int_value);
  else w.floatPercent(id, p.float_value);
}

void writeMapBlock(ChunkWriter& w, const raw::MapBlock& m) {
  w.open(m.chunk_id);
  if (m.amount) {
    if (m.amount->kind == raw::Percent::Kind::Int) w.i16Chunk(0x0030, m.amount->int_value);
    else w.floatChunk(0x0031, m.amount->float_value);
  }
  if (m.file) w.stringChunk(0xA300, *m.file);
  if (m.tiling) w.u16Chunk(0xA351, *m.tiling);
  if (m.tiling_old) w.u16Chunk(0xA350, *m.tiling_old);
  if (m.blur) w.floatChunk(0xA353, *m.blur);
  if (m.blur_old) w.floatChunk(0xA352, *m.blur_old);
  if (m.u_scale) w.floatChunk(0xA354, *m.u_scale);
  if (m.v_scale) w.floatChunk(0xA356, *m.v_scale);
  if (m.u_offset) w.floatChunk(0xA358, *m.u_offset);
  if (m.v_offset) w.floatChunk(0xA35A, *m.v_offset);
  if (m.rotation_deg) w.floatChunk(0xA35C, *m.rotation_deg);
  if (m.col1) w.rgb8Chunk(0xA360, *m.col1);
  if (m.col2) w.rgb8Chunk(0xA362, *m.col2);
  if (m.rcol) w.rgb8Chunk(0xA364, *m.rcol);
  if (m.gcol) w.rgb8Chunk(0xA366, *m.gcol);
  if (m.bcol) w.rgb8Chunk(0xA368, *m.bcol);
  if (m.bump_percent) w.i16Chunk(0xA252, *m.bump_percent);
  w.close();
}

void writeMaterial(ChunkWriter& w, const raw::Material& m) {
  w.open(0xAFFF);
  if (m.name) w.stringChunk(0xA000, *m.name);
  if (m.ambient) writeColorChunk(w, 0xA010, *m.ambient);
  if (m.diffuse) writeColorChunk(w, 0xA020, *m.diffuse);
  if (m.specular) writeColorChunk(w, 0xA030, *m.specular);
  if (m.shininess) writePercent(w, 0xA040, *m.shininess);
  if (m.shin2pct) writePercent(w, 0xA041, *m.shin2pct);
  if (m.shin3pct) writePercent(w, 0xA042, *m.shin3pct);
  if (m.transparency) writePercent(w, 0xA050, *m.transparency);
  if (m.xpfall) writePercent(w, 0xA052, *m.xpfall);
  if (m.refblur) writePercent(w, 0xA053, *m.refblur);
  if (m.self_illum) w.flag(0xA080);
  if (m.two_side) w.flag(0xA081);
  if (m.decal) w.flag(0xA082);
  if (m.additive) w.flag(0xA083);
  if (m.self_ilpct) writePercent(w, 0xA084, *m.self_ilpct);
  if (m.wire) w.flag(0xA085);
  if (m.supersample) w.flag(0xA086);
  if (m.wire_size) w.floatChunk(0xA087, *m.wire_size);
  if (m.facemap) w.flag(0xA088);
  if (m.xpfallin) w.flag(0xA08A);
  if (m.phongsoft) w.flag(0xA08C);
  if (m.wireabs) w.flag(0xA08E);
  if (m.shading) w.i16Chunk(0xA100, *m.shading);
  if (m.use_xpfall) w.flag(0xA240);
  if (m.use_refblur) w.flag(0xA250);
  for (size_t i = 0; i < raw::kMapSlotCount; ++i) {
    if (m.maps[i]) {
      raw::MapBlock b = *m.maps[i];
      b.chunk_id = kMapIds[i];
      writeMapBlock(w, b);
    }
    if (m.masks[i]) {
      raw::MapBlock b = *m.masks[i];
      b.chunk_id = kMaskIds[i];
      writeMapBlock(w, b);
    }
  }
  if (m.acubic) {
    w.open(0xA310);
    w.u8(static_cast<uint8_t>(m.acubic->shade));
    w.u8(static_cast<uint8_t>(m.acubic->antialias));
    w.i16(m.acubic->flags);
    w.i32(m.acubic->map_size);
    w.i32(m.acubic->nth_frame);
    w.close();
  }
  w.close();
}

static void u16Count(ChunkWriter& w, size_t n) {
  assert(n <= 0xFFFF);
  w.u16(static_cast<uint16_t>(n));
}

void writeMesh(ChunkWriter& w, const raw::Mesh& m) {
  w.open(0x4100);
  if (!m.points.empty()) {
    w.open(0x4110);
    u16Count(w, m.points.size());
    for (const auto& p : m.points) w.vec3(p);
    w.close();
  }
  if (!m.point_flags.empty()) {
    w.open(0x4111);
    u16Count(w, m.point_flags.size());
    for (uint16_t f : m.point_flags) w.u16(f);
    w.close();
  }
  if (!m.uvs.empty()) {
    w.open(0x4140);
    u16Count(w, m.uvs.size());
    for (const auto& uv : m.uvs) w.f32(uv.x), w.f32(uv.y);
    w.close();
  }
  if (m.matrix) {
    w.open(0x4160);
    for (float x : *m.matrix) w.f32(x);
    w.close();
  }
  if (m.color) {
    w.open(0x4165);
    w.u8(*m.color);
    w.close();
  }
  if (!m.faces.empty() || !m.groups.empty() || !m.smoothing.empty()) {
    w.open(0x4120);
    u16Count(w, m.faces.size());
    for (const auto& f : m.faces) w.u16(f.a), w.u16(f.b), w.u16(f.c), w.u16(f.flags);
    for (const auto& g : m.groups) {
      w.open(0x4130);
      w.str(g.material);
      u16Count(w, g.faces.size());
      for (uint16_t fi : g.faces) w.u16(fi);
      w.close();
    }
    if (!m.smoothing.empty()) {
      w.open(0x4150);
      for (uint32_t s : m.smoothing) w.u32(s);
      w.close();
    }
    if (!m.boxmap.empty()) {
      w.open(0x4190);
      for (const auto& s : m.boxmap) w.str(s);
      w.close();
    }
    w.close();
  }
  w.close();
}

void writeLight(ChunkWriter& w, const raw::Light& l) {
  w.open(0x4600);
  w.vec3(l.position);
  if (l.color) {
    if (l.color->color_f) w.colorF(*l.color->color_f);
    if (l.color->color_24) w.color24(*l.color->color_24);
    if (l.color->lin_color_24) w.color24(*l.color->lin_color_24, true);
    if (l.color->lin_color_f) w.colorF(*l.color->lin_color_f, true);
  }
  if (l.off) w.flag(0x4620);
  if (l.attenuate) w.flag(0x4625);
  if (l.spot) {
    w.open(0x4610);
    w.vec3(l.spot->target);
    w.f32(l.spot->hotspot_deg);
    w.f32(l.spot->falloff_deg);
    w.close();
  }
  if (l.attenuation_inner) w.floatChunk(0x4659, *l.attenuation_inner);
  if (l.attenuation_outer) w.floatChunk(0x465A, *l.attenuation_outer);
  if (l.multiplier) w.floatChunk(0x465B, *l.multiplier);
  w.close();
}

void writeCamera(ChunkWriter& w, const raw::Camera& c) {
  w.open(0x4700);
  w.vec3(c.position);
  w.vec3(c.target);
  w.f32(c.roll_deg);
  w.f32(c.lens_mm);
  if (c.near_range || c.far_range) {
    w.open(0x4720);
    w.f32(c.near_range.value_or(0.0f));
    w.f32(c.far_range.value_or(0.0f));
    w.close();
  }
  w.close();
}

void writeObject(ChunkWriter& w, const raw::Object& o) {
  w.open(0x4000);
  w.str(o.name);
  for (uint16_t bit = 0; bit < 8; ++bit)
    if (o.flags & (1u << bit)) w.flag(static_cast<uint16_t>(0x4010 + bit));
  if (o.mesh) writeMesh(w, *o.mesh);
  if (o.light) writeLight(w, *o.light);
  if (o.camera) writeCamera(w, *o.camera);
  w.close();
}

std::vector<uint8_t> write3ds(const raw::File& f) {
  ChunkWriter w;
  if (f.root_id == 0x3DAA) {
    w.open(0x3DAA);
    for (const auto& m : f.materials) writeMaterial(w, m);
    w.close();
    return w.take();
  }
  w.open(0x4D4D);
  if (f.m3d_version) w.u32Chunk(0x0002, *f.m3d_version);
  w.open(0x3D3D);
  if (f.mesh_version) w.u32Chunk(0x3D3E, *f.mesh_version);
  if (f.master_scale) w.floatChunk(0x0100, *f.master_scale);
  if (f.ambient_light) writeColorChunk(w, 0x2100, *f.ambient_light);
  for (const auto& m : f.materials) writeMaterial(w, m);
  for (const auto& o : f.objects) writeObject(w, o);
  w.close();
  if (f.keyframer) {
    w.open(0xB000);
    w.open(0xB00A);
    w.i16(f.keyframer->revision);
    w.str(f.keyframer->name);
    w.i32(f.keyframer->animation_length);
    w.close();
    w.close();
  }
  w.close();
  return w.take();
}

}  // namespace p3ds::w3ds
