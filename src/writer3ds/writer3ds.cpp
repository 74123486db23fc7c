// .3ds chunk writer. Chunk layout: docs/FORMAT_3DS.md; ids: reader/chunk_ids.h. The order of
// sub-chunks follows what 3ds Max writes; readers must not depend on it, and the reader's tests
// write other orders on purpose.
#include "writer3ds/writer3ds.h"

#include <cassert>
#include <cstring>
#include <limits>

namespace p3ds::w3ds {

using namespace chunk;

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
  open(linear ? LIN_COLOR_F : COLOR_F);
  f32(c[0]), f32(c[1]), f32(c[2]);
  close();
}

void ChunkWriter::color24(const raw::Rgb8& c, bool linear) {
  open(linear ? LIN_COLOR_24 : COLOR_24);
  u8(c[0]), u8(c[1]), u8(c[2]);
  close();
}

std::vector<uint8_t> ChunkWriter::take() {
  assert(open_.empty());
  std::vector<uint8_t> r = std::move(out_);
  out_.clear();
  return r;
}

uint16_t mapChunkId(raw::MapSlot s) { return raw::kMapChunkIds[static_cast<size_t>(s)]; }
uint16_t maskChunkId(raw::MapSlot s) { return raw::kMaskChunkIds[static_cast<size_t>(s)]; }

void writeColorChunk(ChunkWriter& w, uint16_t id, const raw::ColorChunk& c) {
  w.open(id);
  if (c.color_f) w.colorF(*c.color_f);
  if (c.color_24) w.color24(*c.color_24);
  if (c.lin_color_24) w.color24(*c.lin_color_24, true);
  if (c.lin_color_f) w.colorF(*c.lin_color_f, true);
  w.close();
}

void writePercent(ChunkWriter& w, uint16_t id, const raw::Percent& p) {
  if (p.kind == raw::Percent::Kind::Int)
    w.intPercent(id, p.int_value);
  else
    w.floatPercent(id, p.float_value);
}

void writeMapBlock(ChunkWriter& w, const raw::MapBlock& m) {
  w.open(m.chunk_id);
  if (m.amount) {
    if (m.amount->kind == raw::Percent::Kind::Int)
      w.i16Chunk(INT_PERCENTAGE, m.amount->int_value);
    else
      w.floatChunk(FLOAT_PERCENTAGE, m.amount->float_value);
  }
  if (m.file) w.stringChunk(MAT_MAPNAME, *m.file);
  if (m.tiling) w.u16Chunk(MAT_MAP_TILING, *m.tiling);
  if (m.tiling_old) w.u16Chunk(MAT_MAP_TILINGOLD, *m.tiling_old);
  if (m.blur) w.floatChunk(MAT_MAP_TEXBLUR, *m.blur);
  if (m.blur_old) w.floatChunk(MAT_MAP_TEXBLUR_OLD, *m.blur_old);
  if (m.u_scale) w.floatChunk(MAT_MAP_USCALE, *m.u_scale);
  if (m.v_scale) w.floatChunk(MAT_MAP_VSCALE, *m.v_scale);
  if (m.u_offset) w.floatChunk(MAT_MAP_UOFFSET, *m.u_offset);
  if (m.v_offset) w.floatChunk(MAT_MAP_VOFFSET, *m.v_offset);
  if (m.rotation_deg) w.floatChunk(MAT_MAP_ANG, *m.rotation_deg);
  if (m.col1) w.rgb8Chunk(MAT_MAP_COL1, *m.col1);
  if (m.col2) w.rgb8Chunk(MAT_MAP_COL2, *m.col2);
  if (m.rcol) w.rgb8Chunk(MAT_MAP_RCOL, *m.rcol);
  if (m.gcol) w.rgb8Chunk(MAT_MAP_GCOL, *m.gcol);
  if (m.bcol) w.rgb8Chunk(MAT_MAP_BCOL, *m.bcol);
  if (m.bump_percent) w.i16Chunk(MAT_BUMP_PERCENT, *m.bump_percent);
  w.close();
}

void writeMaterial(ChunkWriter& w, const raw::Material& m) {
  w.open(MAT_ENTRY);
  if (m.name) w.stringChunk(MAT_NAME, *m.name);
  if (m.ambient) writeColorChunk(w, MAT_AMBIENT, *m.ambient);
  if (m.diffuse) writeColorChunk(w, MAT_DIFFUSE, *m.diffuse);
  if (m.specular) writeColorChunk(w, MAT_SPECULAR, *m.specular);
  if (m.shininess) writePercent(w, MAT_SHININESS, *m.shininess);
  if (m.shin2pct) writePercent(w, MAT_SHIN2PCT, *m.shin2pct);
  if (m.shin3pct) writePercent(w, MAT_SHIN3PCT, *m.shin3pct);
  if (m.transparency) writePercent(w, MAT_TRANSPARENCY, *m.transparency);
  if (m.xpfall) writePercent(w, MAT_XPFALL, *m.xpfall);
  if (m.refblur) writePercent(w, MAT_REFBLUR, *m.refblur);
  if (m.self_illum) w.flag(MAT_SELF_ILLUM);
  if (m.two_side) w.flag(MAT_TWO_SIDE);
  if (m.decal) w.flag(MAT_DECAL);
  if (m.additive) w.flag(MAT_ADDITIVE);
  if (m.self_ilpct) writePercent(w, MAT_SELF_ILPCT, *m.self_ilpct);
  if (m.wire) w.flag(MAT_WIRE);
  if (m.supersample) w.flag(MAT_SUPERSMP);
  if (m.wire_size) w.floatChunk(MAT_WIRESIZE, *m.wire_size);
  if (m.facemap) w.flag(MAT_FACEMAP);
  if (m.xpfallin) w.flag(MAT_XPFALLIN);
  if (m.phongsoft) w.flag(MAT_PHONGSOFT);
  if (m.wireabs) w.flag(MAT_WIREABS);
  if (m.shading) w.i16Chunk(MAT_SHADING, *m.shading);
  if (m.use_xpfall) w.flag(MAT_USE_XPFALL);
  if (m.use_refblur) w.flag(MAT_USE_REFBLUR);
  for (size_t i = 0; i < raw::kMapSlotCount; ++i) {
    if (m.maps[i]) {
      raw::MapBlock b = *m.maps[i];
      b.chunk_id = raw::kMapChunkIds[i];
      writeMapBlock(w, b);
    }
    if (m.masks[i]) {
      raw::MapBlock b = *m.masks[i];
      b.chunk_id = raw::kMaskChunkIds[i];
      writeMapBlock(w, b);
    }
  }
  if (m.acubic) {
    w.open(MAT_ACUBIC);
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
  w.open(N_TRI_OBJECT);
  if (!m.points.empty()) {
    w.open(POINT_ARRAY);
    u16Count(w, m.points.size());
    for (const auto& p : m.points) w.vec3(p);
    w.close();
  }
  if (!m.point_flags.empty()) {
    w.open(POINT_FLAG_ARRAY);
    u16Count(w, m.point_flags.size());
    for (uint16_t f : m.point_flags) w.u16(f);
    w.close();
  }
  if (!m.uvs.empty()) {
    w.open(TEX_VERTS);
    u16Count(w, m.uvs.size());
    for (const auto& uv : m.uvs) w.f32(uv.x), w.f32(uv.y);
    w.close();
  }
  if (m.matrix) {
    w.open(MESH_MATRIX);
    for (float x : *m.matrix) w.f32(x);
    w.close();
  }
  if (m.color) {
    w.open(MESH_COLOR);
    w.u8(*m.color);
    w.close();
  }
  if (!m.faces.empty() || !m.groups.empty() || !m.smoothing.empty()) {
    w.open(FACE_ARRAY);
    u16Count(w, m.faces.size());
    for (const auto& f : m.faces) w.u16(f.a), w.u16(f.b), w.u16(f.c), w.u16(f.flags);
    for (const auto& g : m.groups) {
      w.open(MSH_MAT_GROUP);
      w.str(g.material);
      u16Count(w, g.faces.size());
      for (uint16_t fi : g.faces) w.u16(fi);
      w.close();
    }
    if (!m.smoothing.empty()) {
      w.open(SMOOTH_GROUP);
      for (uint32_t s : m.smoothing) w.u32(s);
      w.close();
    }
    if (!m.boxmap.empty()) {
      w.open(MSH_BOXMAP);
      for (const auto& s : m.boxmap) w.str(s);
      w.close();
    }
    w.close();
  }
  w.close();
}

void writeLight(ChunkWriter& w, const raw::Light& l) {
  w.open(N_DIRECT_LIGHT);
  w.vec3(l.position);
  if (l.color) {
    if (l.color->color_f) w.colorF(*l.color->color_f);
    if (l.color->color_24) w.color24(*l.color->color_24);
    if (l.color->lin_color_24) w.color24(*l.color->lin_color_24, true);
    if (l.color->lin_color_f) w.colorF(*l.color->lin_color_f, true);
  }
  if (l.off) w.flag(DL_OFF);
  if (l.attenuate) w.flag(DL_ATTENUATE);
  if (l.spot) {
    w.open(DL_SPOTLIGHT);
    w.vec3(l.spot->target);
    w.f32(l.spot->hotspot_deg);
    w.f32(l.spot->falloff_deg);
    w.close();
  }
  if (l.attenuation_inner) w.floatChunk(DL_INNER_RANGE, *l.attenuation_inner);
  if (l.attenuation_outer) w.floatChunk(DL_OUTER_RANGE, *l.attenuation_outer);
  if (l.multiplier) w.floatChunk(DL_MULTIPLIER, *l.multiplier);
  w.close();
}

void writeCamera(ChunkWriter& w, const raw::Camera& c) {
  w.open(N_CAMERA);
  w.vec3(c.position);
  w.vec3(c.target);
  w.f32(c.roll_deg);
  w.f32(c.lens_mm);
  if (c.near_range || c.far_range) {
    w.open(CAM_RANGES);
    w.f32(c.near_range.value_or(0.0f));
    w.f32(c.far_range.value_or(0.0f));
    w.close();
  }
  w.close();
}

void writeObject(ChunkWriter& w, const raw::Object& o) {
  w.open(NAMED_OBJECT);
  w.str(o.name);
  for (uint16_t bit = 0; bit < 8; ++bit)
    if (o.flags & (1u << bit)) w.flag(static_cast<uint16_t>(OBJ_FLAGS_FIRST + bit));
  if (o.mesh) writeMesh(w, *o.mesh);
  if (o.light) writeLight(w, *o.light);
  if (o.camera) writeCamera(w, *o.camera);
  w.close();
}

std::vector<uint8_t> write3ds(const raw::File& f) {
  ChunkWriter w;
  if (f.root_id == MLIBMAGIC) {
    w.open(MLIBMAGIC);
    for (const auto& m : f.materials) writeMaterial(w, m);
    w.close();
    return w.take();
  }
  w.open(M3DMAGIC);
  if (f.m3d_version) w.u32Chunk(M3D_VERSION, *f.m3d_version);
  w.open(MDATA);
  if (f.mesh_version) w.u32Chunk(MESH_VERSION, *f.mesh_version);
  if (f.master_scale) w.floatChunk(MASTER_SCALE, *f.master_scale);
  if (f.ambient_light) writeColorChunk(w, AMBIENT_LIGHT, *f.ambient_light);
  for (const auto& m : f.materials) writeMaterial(w, m);
  for (const auto& o : f.objects) writeObject(w, o);
  w.close();
  if (f.keyframer || f.kfdata) {
    w.open(KFDATA);
    if (f.keyframer) {
      w.open(KFHDR);
      w.i16(f.keyframer->revision);
      w.str(f.keyframer->name);
      w.i32(f.keyframer->animation_length);
      w.close();
    }
    if (f.kfdata) writeKeyframerContents(w, *f.kfdata);
    w.close();
  }
  w.close();
  return w.take();
}

void writeKeyHeader(ChunkWriter& w, const raw::KeyHeader& h) {
  w.i32(h.frame);
  w.u16(h.flags);
  const std::optional<float>* fields[] = {&h.tension, &h.continuity, &h.bias, &h.ease_to, &h.ease_from};
  for (int bit = 0; bit < 5; ++bit) {
    if (h.flags & (1u << bit)) w.f32(fields[bit]->value_or(0.0f));
  }
}

namespace {
void writeValue(ChunkWriter& w, const glm::vec3& v) { w.vec3(v); }
void writeValue(ChunkWriter& w, float v) { w.f32(v); }
void writeValue(ChunkWriter& w, const raw::RotationValue& v) { w.f32(v.angle), w.vec3(v.axis); }
void writeValue(ChunkWriter& w, const std::string& v) { w.str(v); }
void writeValue(ChunkWriter&, const raw::NoValue&) {}

template <class V>
void writeTrack(ChunkWriter& w, uint16_t id, const std::optional<raw::Track<V>>& t) {
  if (!t) return;
  w.open(id);
  w.u16(t->flags);
  w.u32(t->reserved[0]);
  w.u32(t->reserved[1]);
  w.u32(t->key_count);
  for (const raw::TrackKey<V>& k : t->keys) {
    writeKeyHeader(w, k.header);
    writeValue(w, k.value);
  }
  w.close();
}
}  // namespace

void writeKeyframerNode(ChunkWriter& w, const raw::KeyframerNode& n) {
  w.open(n.tag);
  if (n.node_id) w.u16Chunk(0xB030, *n.node_id);
  if (n.header) {
    w.open(0xB010);
    w.str(n.header->name);
    w.u16(n.header->flags1);
    w.u16(n.header->flags2);
    w.u16(n.header->parent);
    w.close();
  }
  if (n.instance_name) w.stringChunk(0xB011, *n.instance_name);
  if (n.pivot) w.open(0xB013), w.vec3(*n.pivot), w.close();
  if (n.bound_box) w.open(0xB014), w.vec3((*n.bound_box)[0]), w.vec3((*n.bound_box)[1]), w.close();
  if (n.morph_smooth) w.floatChunk(0xB015, *n.morph_smooth);
  writeTrack(w, 0xB020, n.position);
  writeTrack(w, 0xB021, n.rotation);
  writeTrack(w, 0xB022, n.scale);
  writeTrack(w, 0xB023, n.fov);
  writeTrack(w, 0xB024, n.roll);
  writeTrack(w, 0xB025, n.color);
  writeTrack(w, 0xB026, n.morph);
  writeTrack(w, 0xB027, n.hotspot);
  writeTrack(w, 0xB028, n.falloff);
  writeTrack(w, 0xB029, n.hide);
  w.close();
}

void writeKeyframerContents(ChunkWriter& w, const raw::Keyframer& k) {
  if (k.segment) w.open(0xB008), w.i32((*k.segment)[0]), w.i32((*k.segment)[1]), w.close();
  if (k.current_frame) w.open(0xB009), w.i32(*k.current_frame), w.close();
  for (const raw::KeyframerNode& n : k.nodes) writeKeyframerNode(w, n);
}

}  // namespace p3ds::w3ds
