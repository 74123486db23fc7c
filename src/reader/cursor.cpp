#include "reader/cursor.h"

#include "reader/reader.h"

namespace p3ds::read3ds_detail {

namespace {
// A hostile file can hold one problem every 6 bytes; past kMaxDiagnostics only a count is kept
// so that memory stays bounded (the first problems are the informative ones).
constexpr size_t kMaxDiagnostics = 1000;
}  // namespace

size_t checkedCount(Cursor& cur, size_t entry, uint16_t& declared, bool& ok) {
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

std::string Walker::where() const {
  std::string w;
  for (size_t i = 0; i < path_.size(); ++i) {
    if (i) w += '/';
    w += chunkName(path_[i]);
  }
  return w;
}

bool Walker::room() {
  if (diag_.items().size() < kMaxDiagnostics) return true;
  ++suppressed_;
  return false;
}

void Walker::error(uint64_t off, std::string msg) {
  if (room()) diag_.errorAt(off, where(), std::move(msg));
}

void Walker::warn(uint64_t off, std::string msg) {
  if (room()) diag_.warnAt(off, where(), std::move(msg));
}

void Walker::finish() {
  if (suppressed_)
    diag_.warn("", std::to_string(suppressed_) + " further diagnostic(s) not listed (limit " +
                       std::to_string(kMaxDiagnostics) + ")");
}

void Walker::tooFewForAHeader(uint64_t pos, uint64_t left) {
  warn(pos, std::to_string(left) +
                " byte(s) left before the end of the parent, too few for a chunk header; ignored");
}

void Walker::lengthTooShort(uint64_t pos, uint32_t len) {
  error(pos, "chunk length " + std::to_string(len) + " is less than 6; rest of the parent skipped");
}

void Walker::lengthPastParent(uint64_t pos, uint32_t len, uint64_t end) {
  warn(pos, "chunk length " + std::to_string(len) + " exceeds parent end " + hexOffset(end) + "; clamped");
}

void Walker::tooDeep(uint64_t pos) {
  error(pos, "chunk nesting deeper than " + std::to_string(max_depth_) + "; skipped");
}

void Walker::shortPayload(const Chunk& c, size_t need) {
  error(c.start, "payload of " + std::to_string(c.end - c.payload()) + " byte(s), need " +
                     std::to_string(need) + "; ignored");
}

void Walker::flagPayload(const Chunk& c) {
  if (c.end > c.payload())
    warn(c.start,
         "flag chunk carries " + std::to_string(c.end - c.payload()) + " unexpected byte(s); flag set");
}

}  // namespace p3ds::read3ds_detail
