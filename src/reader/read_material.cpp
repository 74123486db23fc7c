// MAT_ENTRY: colours, percentages, flags and the map blocks (docs/FORMAT_3DS.md, materials).
#include "reader/chunk_ids.h"
#include "reader/read_parts.h"

namespace p3ds::read3ds_detail {

using namespace chunk;

namespace {

bool percentSub(Walker& w, const Chunk& c, std::optional<raw::Percent>& p) {
  if (c.id == INT_PERCENTAGE) {
    if (auto v = w.leaf<int16_t>(c)) {
      raw::Percent q;
      q.kind = raw::Percent::Kind::Int;
      q.int_value = *v;
      p = q;
    }
    return true;
  }
  if (c.id == FLOAT_PERCENTAGE) {
    // A fraction 0..1, as Autodesk's readers take it (lib3ds ignores this kind).
    if (auto v = w.leaf<float>(c)) {
      raw::Percent q;
      q.kind = raw::Percent::Kind::Float;
      q.float_value = *v;
      p = q;
    }
    return true;
  }
  return false;
}

std::optional<raw::Percent> percent(Walker& w, const Chunk& pc) {
  std::optional<raw::Percent> p;
  w.walk(pc.payload(), pc.end, [&](const Chunk& c) { percentSub(w, c, p); });
  if (!p) w.warn(pc.start, "percentage chunk without an INT_PERCENTAGE or FLOAT_PERCENTAGE sub-chunk");
  return p;
}

raw::MapBlock mapBlock(Walker& w, const Chunk& mc) {
  raw::MapBlock m;
  m.chunk_id = mc.id;
  m.offset = mc.start;
  w.walk(mc.payload(), mc.end, [&](const Chunk& c) {
    if (percentSub(w, c, m.amount)) return;
    switch (c.id) {
      case MAT_MAPNAME:
        m.file = w.stringPayload(c);
        break;
      case MAT_MAP_TILING:
        if (auto v = w.leaf<uint16_t>(c)) m.tiling = *v;
        break;
      case MAT_MAP_TILINGOLD:
        if (auto v = w.leaf<uint16_t>(c)) m.tiling_old = *v;
        break;
      case MAT_MAP_TEXBLUR:
        if (auto v = w.leaf<float>(c)) m.blur = *v;
        break;
      case MAT_MAP_TEXBLUR_OLD:
        if (auto v = w.leaf<float>(c)) m.blur_old = *v;
        break;
      case MAT_MAP_USCALE:
        if (auto v = w.leaf<float>(c)) m.u_scale = *v;
        break;
      case MAT_MAP_VSCALE:
        if (auto v = w.leaf<float>(c)) m.v_scale = *v;
        break;
      case MAT_MAP_UOFFSET:
        if (auto v = w.leaf<float>(c)) m.u_offset = *v;
        break;
      case MAT_MAP_VOFFSET:
        if (auto v = w.leaf<float>(c)) m.v_offset = *v;
        break;
      case MAT_MAP_ANG:
        if (auto v = w.leaf<float>(c)) m.rotation_deg = *v;
        break;
      case MAT_MAP_COL1:
      case MAT_MAP_COL2:
      case MAT_MAP_RCOL:
      case MAT_MAP_GCOL:
      case MAT_MAP_BCOL: {
        Cursor cur = w.payload(c);
        raw::Rgb8 v{};
        if (!cur.rgb8(v)) {
          w.shortPayload(c, 3);
          break;
        }
        (c.id == MAT_MAP_COL1   ? m.col1
         : c.id == MAT_MAP_COL2 ? m.col2
         : c.id == MAT_MAP_RCOL ? m.rcol
         : c.id == MAT_MAP_GCOL ? m.gcol
                                : m.bcol) = v;
        break;
      }
      case MAT_BUMP_PERCENT:  // a raw int16, as Autodesk's readers store it
        if (auto v = w.leaf<int16_t>(c)) m.bump_percent = *v;
        break;
      default:
        break;
    }
  });
  return m;
}

// The flag chunk's field in m, or nullptr when id is no material flag.
bool* materialFlag(raw::Material& m, uint16_t id) {
  switch (id) {
    case MAT_SELF_ILLUM:
      return &m.self_illum;
    case MAT_TWO_SIDE:
      return &m.two_side;
    case MAT_DECAL:
      return &m.decal;
    case MAT_ADDITIVE:
      return &m.additive;
    case MAT_WIRE:
      return &m.wire;
    case MAT_SUPERSMP:
      return &m.supersample;
    case MAT_FACEMAP:
      return &m.facemap;
    case MAT_XPFALLIN:
      return &m.xpfallin;
    case MAT_PHONGSOFT:
      return &m.phongsoft;
    case MAT_WIREABS:
      return &m.wireabs;
    case MAT_USE_XPFALL:
      return &m.use_xpfall;
    case MAT_USE_REFBLUR:
      return &m.use_refblur;
    default:
      return nullptr;
  }
}

}  // namespace

bool readColorSub(Walker& w, const Chunk& c, raw::ColorChunk& col) {
  Cursor cur = w.payload(c);
  switch (c.id) {
    case COLOR_F:
    case LIN_COLOR_F: {
      raw::RgbF v{};
      if (!cur.rgbf(v)) {
        w.shortPayload(c, 12);
        return true;
      }
      (c.id == COLOR_F ? col.color_f : col.lin_color_f) = v;
      return true;
    }
    case COLOR_24:
    case LIN_COLOR_24: {
      raw::Rgb8 v{};
      if (!cur.rgb8(v)) {
        w.shortPayload(c, 3);
        return true;
      }
      (c.id == COLOR_24 ? col.color_24 : col.lin_color_24) = v;
      return true;
    }
    default:
      return false;
  }
}

raw::ColorChunk readColor(Walker& w, const Chunk& cc) {
  raw::ColorChunk col;
  w.walk(cc.payload(), cc.end, [&](const Chunk& c) { readColorSub(w, c, col); });
  if (col.empty()) w.warn(cc.start, "colour chunk without a colour sub-chunk");
  return col;
}

raw::Material readMaterial(Walker& w, const Chunk& mc) {
  raw::Material m;
  m.offset = mc.start;
  w.walk(mc.payload(), mc.end, [&](const Chunk& c) {
    switch (c.id) {
      case MAT_NAME:
        m.name = w.stringPayload(c);
        return;
      case MAT_AMBIENT:
        m.ambient = readColor(w, c);
        return;
      case MAT_DIFFUSE:
        m.diffuse = readColor(w, c);
        return;
      case MAT_SPECULAR:
        m.specular = readColor(w, c);
        return;
      case MAT_SHININESS:
        m.shininess = percent(w, c);
        return;
      case MAT_SHIN2PCT:
        m.shin2pct = percent(w, c);
        return;
      case MAT_SHIN3PCT:
        m.shin3pct = percent(w, c);
        return;
      case MAT_TRANSPARENCY:
        m.transparency = percent(w, c);
        return;
      case MAT_XPFALL:
        m.xpfall = percent(w, c);
        return;
      case MAT_REFBLUR:
        m.refblur = percent(w, c);
        return;
      case MAT_SELF_ILPCT:
        m.self_ilpct = percent(w, c);
        return;
      case MAT_WIRESIZE:
        if (auto v = w.leaf<float>(c)) m.wire_size = *v;
        return;
      case MAT_SHADING:
        if (auto v = w.leaf<int16_t>(c)) m.shading = *v;
        return;
      case MAT_ACUBIC: {
        Cursor cur = w.payload(c);
        raw::Acubic a;
        if (cur.get(a.shade) && cur.get(a.antialias) && cur.i16(a.flags) && cur.i32(a.map_size) &&
            cur.i32(a.nth_frame))
          m.acubic = a;
        else
          w.shortPayload(c, 12);
        return;
      }
      default:
        break;
    }
    if (bool* flag = materialFlag(m, c.id)) {
      // Header-only chunks are valid flags (Assimp drops them all).
      w.flagPayload(c);
      *flag = true;
      return;
    }
    for (size_t i = 0; i < raw::kMapSlotCount; ++i) {
      if (c.id == raw::kMapChunkIds[i]) {
        m.maps[i] = mapBlock(w, c);
        return;
      }
      if (c.id == raw::kMaskChunkIds[i]) {
        m.masks[i] = mapBlock(w, c);
        return;
      }
    }
    // Unknown (SXP data, XDATA, ...): skipped by length.
  });
  return m;
}

}  // namespace p3ds::read3ds_detail
