// KFDATA: the keyframer section. Only its header (KFHDR) is decoded; node chunks are skipped
// by length.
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

}  // namespace

void readKeyframer(Walker& w, const Chunk& kc, raw::File& file) {
  w.walk(kc.payload(), kc.end, [&](const Chunk& c) {
    if (c.id == KFHDR) header(w, c, file);
  });
}

}  // namespace p3ds::read3ds_detail
