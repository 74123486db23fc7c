// NAMED_OBJECT and the light or camera it holds (docs/FORMAT_3DS.md, objects).
#include "reader/chunk_ids.h"
#include "reader/read_parts.h"

namespace p3ds::read3ds_detail {

using namespace chunk;

namespace {

raw::Light light(Walker& w, const Chunk& lc) {
  raw::Light l;
  Cursor cur = w.payload(lc);
  if (!cur.vec3(l.position)) {
    w.shortPayload(lc, 12);
    return l;
  }
  w.walk(cur.pos(), lc.end, [&](const Chunk& c) {
    raw::ColorChunk col = l.color.value_or(raw::ColorChunk{});
    if (readColorSub(w, c, col)) {
      l.color = col;
      return;
    }
    switch (c.id) {
      case DL_SPOTLIGHT: {
        Cursor sc = w.payload(c);
        raw::Light::Spot s;
        if (sc.vec3(s.target) && sc.f32(s.hotspot_deg) && sc.f32(s.falloff_deg))
          l.spot = s;
        else
          w.shortPayload(c, 20);
        break;  // its sub-chunks (shadows, roll, ...) are not needed
      }
      case DL_OFF:
        w.flagPayload(c);
        l.off = true;
        break;
      case DL_ATTENUATE:
        w.flagPayload(c);
        l.attenuate = true;
        break;
      case DL_MULTIPLIER:
        if (auto v = w.leaf<float>(c)) l.multiplier = *v;
        break;
      case DL_INNER_RANGE:
        if (auto v = w.leaf<float>(c)) l.attenuation_inner = *v;
        break;
      case DL_OUTER_RANGE:
        if (auto v = w.leaf<float>(c)) l.attenuation_outer = *v;
        break;
      default:
        break;
    }
  });
  return l;
}

raw::Camera camera(Walker& w, const Chunk& cc) {
  raw::Camera k;
  Cursor cur = w.payload(cc);
  if (!(cur.vec3(k.position) && cur.vec3(k.target) && cur.f32(k.roll_deg) && cur.f32(k.lens_mm))) {
    w.shortPayload(cc, 32);
    return k;
  }
  w.walk(cur.pos(), cc.end, [&](const Chunk& c) {
    if (c.id == CAM_RANGES) {
      Cursor rc = w.payload(c);
      float n = 0, f = 0;
      if (rc.f32(n) && rc.f32(f))
        k.near_range = n, k.far_range = f;
      else
        w.shortPayload(c, 8);
    }
  });
  return k;
}

}  // namespace

raw::Object readNamedObject(Walker& w, const Chunk& oc, const ReadOptions& options) {
  raw::Object o;
  o.offset = oc.start;
  Cursor cur = w.payload(oc);
  if (!cur.str(o.name)) w.error(oc.start, "object without a name");
  w.walk(cur.pos(), oc.end, [&](const Chunk& c) {
    if (c.id >= OBJ_FLAGS_FIRST && c.id <= OBJ_FLAGS_LAST) {
      o.flags |= 1u << (c.id - OBJ_FLAGS_FIRST);
      return;
    }
    switch (c.id) {
      case N_TRI_OBJECT:
        if (options.meshes) o.mesh = readMesh(w, c);
        break;
      case N_DIRECT_LIGHT:
        if (options.lights) o.light = light(w, c);
        break;
      case N_CAMERA:
        if (options.cameras) o.camera = camera(w, c);
        break;
      default:
        break;
    }
  });
  return o;
}

}  // namespace p3ds::read3ds_detail
