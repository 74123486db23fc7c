// KFDATA: the keyframer section — KFHDR, KFSEG, KFCURTIME and every node chunk with its header
// chunks and tracks (layout in raw_keyframer.h). Key counts are checked against the bytes
// present before anything is reserved, and a track's loop ends with its bytes.
#include "reader/chunk_ids.h"
#include "reader/read_parts.h"

namespace p3ds::read3ds_detail {

using namespace chunk;

namespace {

void header(Walker& w, const Chunk& c, raw::File& file) {
  Cursor cur = w.payload(c);
  raw::KeyframerHeader h;
  if (!cur.i16(h.revision)) {
    w.shortPayload(c, 2);
    return;
  }
  cur.str(h.name);
  if (!cur.i32(h.animation_length)) w.warn(c.start, "keyframer header without an animation length");
  file.keyframer = h;
}

bool keyHeader(Cursor& cur, raw::KeyHeader& h) {
  if (!(cur.i32(h.frame) && cur.u16(h.flags))) return false;
  // One float per flag bit, in bit order (FTK R3 / lib3ds tcb.c); other bits carry nothing.
  std::optional<float>* fields[] = {&h.tension, &h.continuity, &h.bias, &h.ease_to, &h.ease_from};
  for (int bit = 0; bit < 5; ++bit) {
    if (!(h.flags & (1u << bit))) continue;
    float v = 0;
    if (!cur.f32(v)) return false;
    *fields[bit] = v;
  }
  return true;
}

template <class V, class ReadValue>
std::optional<raw::Track<V>> track(Walker& w, const Chunk& c, uint64_t min_value_bytes,
                                   ReadValue&& readValue) {
  Cursor cur = w.payload(c);
  raw::Track<V> t;
  t.offset = c.start;
  if (!(cur.u16(t.flags) && cur.u32(t.reserved[0]) && cur.u32(t.reserved[1]) && cur.u32(t.key_count))) {
    w.shortPayload(c, 14);
    return std::nullopt;
  }
  // A key takes at least its frame and flags (6 bytes) and its value.
  const uint64_t room = cur.left() / (6 + min_value_bytes);
  if (t.key_count > room) {
    w.warn(c.start, "track header claims " + std::to_string(t.key_count) +
                        " key(s), the chunk has room for at most " + std::to_string(room) +
                        "; the keys present are read");
  }
  t.keys.reserve(static_cast<size_t>(std::min<uint64_t>(t.key_count, room)));
  for (uint32_t i = 0; i < t.key_count && cur.left() > 0; ++i) {
    raw::TrackKey<V> k;
    const uint64_t at = cur.pos();
    if (!keyHeader(cur, k.header) || !readValue(cur, k.value)) {
      w.error(at, "key " + std::to_string(i) + " of " + std::to_string(t.key_count) +
                      " cut short by the end of the chunk; " + std::to_string(t.keys.size()) +
                      " key(s) kept");
      return t;
    }
    t.keys.push_back(std::move(k));
  }
  if (t.keys.size() < t.key_count && t.key_count <= room) {
    w.warn(c.start, "track header claims " + std::to_string(t.key_count) + " key(s), " +
                        std::to_string(t.keys.size()) + " present");
  }
  if (cur.left() > 0) w.warn(cur.pos(), std::to_string(cur.left()) + " byte(s) after the last key; ignored");
  return t;
}

bool vec3Value(Cursor& k, glm::vec3& v) { return k.vec3(v); }
bool floatValue(Cursor& k, float& v) { return k.f32(v); }

raw::KeyframerNode node(Walker& w, const Chunk& nc) {
  raw::KeyframerNode n;
  n.tag = nc.id;
  n.offset = nc.start;
  w.walk(nc.payload(), nc.end, [&](const Chunk& c) {
    switch (c.id) {
      case NODE_ID:
        if (auto v = w.leaf<uint16_t>(c)) n.node_id = *v;
        break;
      case NODE_HDR: {
        Cursor cur = w.payload(c);
        raw::NodeHeader h;
        cur.str(h.name);
        if (cur.u16(h.flags1) && cur.u16(h.flags2) && cur.u16(h.parent))
          n.header = std::move(h);
        else
          w.error(c.start, "node header cut short after the name \"" + h.name +
                               "\" (flags and parent need 6 bytes); ignored");
        break;
      }
      case INSTANCE_NAME: {
        Cursor cur = w.payload(c);
        std::string s;
        cur.str(s);
        n.instance_name = std::move(s);
        break;
      }
      case PIVOT: {
        Cursor cur = w.payload(c);
        glm::vec3 v{0.0f};
        if (cur.vec3(v))
          n.pivot = v;
        else
          w.shortPayload(c, 12);
        break;
      }
      case BOUNDBOX: {
        Cursor cur = w.payload(c);
        std::array<glm::vec3, 2> b{};
        if (cur.vec3(b[0]) && cur.vec3(b[1]))
          n.bound_box = b;
        else
          w.shortPayload(c, 24);
        break;
      }
      case MORPH_SMOOTH:
        if (auto v = w.leaf<float>(c)) n.morph_smooth = *v;
        break;
      case POS_TRACK_TAG:
        n.position = track<glm::vec3>(w, c, 12, vec3Value);
        break;
      case SCL_TRACK_TAG:
        n.scale = track<glm::vec3>(w, c, 12, vec3Value);
        break;
      case COL_TRACK_TAG:
        n.color = track<glm::vec3>(w, c, 12, vec3Value);
        break;
      case ROT_TRACK_TAG:
        n.rotation = track<raw::RotationValue>(
            w, c, 16, [](Cursor& k, raw::RotationValue& v) { return k.f32(v.angle) && k.vec3(v.axis); });
        break;
      case FOV_TRACK_TAG:
        n.fov = track<float>(w, c, 4, floatValue);
        break;
      case ROLL_TRACK_TAG:
        n.roll = track<float>(w, c, 4, floatValue);
        break;
      case HOT_TRACK_TAG:
        n.hotspot = track<float>(w, c, 4, floatValue);
        break;
      case FALL_TRACK_TAG:
        n.falloff = track<float>(w, c, 4, floatValue);
        break;
      case MORPH_TRACK_TAG:
        n.morph = track<std::string>(w, c, 1, [](Cursor& k, std::string& v) { return k.str(v); });
        break;
      case HIDE_TRACK_TAG:
        n.hide = track<raw::NoValue>(w, c, 0, [](Cursor&, raw::NoValue&) { return true; });
        break;
      default:
        break;
    }
  });
  return n;
}

}  // namespace

void readKeyframer(Walker& w, const Chunk& kc, raw::File& file) {
  raw::Keyframer kf;
  w.walk(kc.payload(), kc.end, [&](const Chunk& c) {
    switch (c.id) {
      case KFHDR:
        header(w, c, file);
        break;
      case KFSEG: {
        Cursor cur = w.payload(c);
        std::array<int32_t, 2> seg{};
        if (cur.i32(seg[0]) && cur.i32(seg[1]))
          kf.segment = seg;
        else
          w.shortPayload(c, 8);
        break;
      }
      case KFCURTIME:
        if (auto v = w.leaf<int32_t>(c)) kf.current_frame = *v;
        break;
      case AMBIENT_NODE_TAG:
      case OBJECT_NODE_TAG:
      case CAMERA_NODE_TAG:
      case TARGET_NODE_TAG:
      case LIGHT_NODE_TAG:
      case L_TARGET_NODE_TAG:
      case SPOTLIGHT_NODE_TAG:
        kf.nodes.push_back(node(w, c));
        break;
      default:
        break;
    }
  });
  file.kfdata = std::move(kf);
}

}  // namespace p3ds::read3ds_detail
