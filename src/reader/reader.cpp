// The .3ds / .mli reader: the root chunk and MDATA, handing materials, objects and the
// keyframer to their decoders (read_material.cpp, read_object.cpp, read_mesh.cpp,
// read_keyframer.cpp) through the bounds-checked walk of cursor.h.
//
// The readers' rules it follows are in docs/FORMAT_3DS.md; they avoid what peer readers get
// wrong (a zero length that loops, fixed-size name buffers that overrun, trailing bytes that
// fail a whole file, payload-less flag chunks dropped).
#include "reader/reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "core/file.h"
#include "core/heap.h"
#include "reader/chunk_ids.h"
#include "reader/read_parts.h"

namespace p3ds {

namespace {

using namespace chunk;
using read3ds_detail::Chunk;
using read3ds_detail::Cursor;
using read3ds_detail::kHeader;
using read3ds_detail::Walker;

class FileReader {
 public:
  FileReader(ByteSource& bytes, ReadResult& out, const ReadOptions& opt)
      : b_(bytes), out_(out), opt_(opt), w_(bytes, out.diagnostics, opt.max_depth) {}

  void run();
  void finish() { w_.finish(); }

 private:
  ByteSource& b_;
  ReadResult& out_;
  const ReadOptions& opt_;
  Walker w_;

  void root(const Chunk& c);
  void mdataChild(const Chunk& c);
};

void FileReader::run() {
  raw::File& f = out_.file;
  Diagnostics& diag = out_.diagnostics;
  f.size = b_.size();
  if (b_.size() == 0) {
    diag.error("", "empty file (0 bytes), not a 3DS file");
    return;
  }
  if (b_.size() < kHeader) {
    diag.error("", "file of " + std::to_string(b_.size()) +
                       " byte(s) is too short for a 3DS chunk header, not a 3DS file");
    return;
  }
  Cursor c(b_, 0, b_.size());
  uint16_t id = 0;
  uint32_t len = 0;
  c.u16(id);
  c.u32(len);
  if (id != M3DMAGIC && id != MLIBMAGIC) {
    diag.errorAt(
        0, "",
        "first chunk is " + chunkName(id) + ", not M3DMAGIC (0x4D4D) or MLIBMAGIC (0x3DAA): not a 3DS file");
    return;
  }
  out_.ok = true;
  f.root_id = id;
  Walker::Scope s(w_, id);
  if (len < kHeader) {
    w_.error(0, "root chunk length " + std::to_string(len) + " is less than 6; nothing read");
    return;
  }
  uint64_t end = len;
  if (end > b_.size()) {
    w_.warn(0, "root chunk length " + std::to_string(len) + " exceeds the file size " +
                   std::to_string(b_.size()) + "; clamped (file truncated?)");
    end = b_.size();
  }
  // Trailing bytes after the root are ignored (Assimp fails whole files over them).
  root(Chunk{id, 0, end});
}

void FileReader::root(const Chunk& rc) {
  raw::File& f = out_.file;
  w_.walk(rc.payload(), rc.end, [&](const Chunk& c) {
    switch (c.id) {
      case M3D_VERSION:
        if (auto v = w_.leaf<uint32_t>(c)) f.m3d_version = *v;
        break;
      case MDATA:
        w_.walk(c.payload(), c.end, [&](const Chunk& m) { mdataChild(m); });
        break;
      case KFDATA:
        if (opt_.keyframer) read3ds_detail::readKeyframer(w_, c, f);
        break;
      case MAT_ENTRY:  // .mli: materials directly under the root
        if (opt_.materials) f.materials.push_back(read3ds_detail::readMaterial(w_, c));
        break;
      default:
        // Tolerate MDATA's children directly under the root (harmless, unknown ones are skipped).
        mdataChild(c);
        break;
    }
  });
}

void FileReader::mdataChild(const Chunk& c) {
  raw::File& f = out_.file;
  switch (c.id) {
    case MESH_VERSION:
      if (auto v = w_.leaf<uint32_t>(c)) f.mesh_version = *v;
      break;
    case MASTER_SCALE:
      if (auto v = w_.leaf<float>(c)) f.master_scale = *v;
      break;
    case AMBIENT_LIGHT:
      f.ambient_light = read3ds_detail::readColor(w_, c);
      break;
    case MAT_ENTRY:
      if (opt_.materials) f.materials.push_back(read3ds_detail::readMaterial(w_, c));
      break;
    case NAMED_OBJECT:
      if (opt_.meshes || opt_.lights || opt_.cameras)
        f.objects.push_back(read3ds_detail::readNamedObject(w_, c, opt_));
      break;
    default:
      break;  // views, backgrounds, fog, shadows, ...: skipped by length
  }
}

}  // namespace

ReadResult read3ds(std::span<const uint8_t> bytes, const std::string& filename, const ReadOptions& options) {
  ReadResult r;
  r.diagnostics = Diagnostics(filename);
  ByteSource src(bytes);
  FileReader reader(src, r, options);
  reader.run();
  reader.finish();
  return r;
}

namespace {

ReadResult readFailure(const std::string& name, const char* why) {
  ReadResult r;
  r.diagnostics = Diagnostics(name);
  r.diagnostics.error("", why);
  return r;
}

}  // namespace

ReadResult read3dsFile(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string name = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (e == EISDIR) return readFailure(name, "is a directory, not a 3DS file");
    // A path through a regular file (ENOTDIR) or a dangling link is as absent as ENOENT.
    std::error_code ec;
    return readFailure(name, e != ENOENT && std::filesystem::exists(path, ec)
                                 ? "cannot open the file for reading"
                                 : "no such file");
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    const bool dir = S_ISDIR(st.st_mode);
    ::close(fd);
    return readFailure(name, dir ? "is a directory, not a 3DS file" : "read error");
  }
  if (!S_ISREG(st.st_mode)) {  // a pipe or a device: its bytes exist only as they are read (core/file.h)
    ::close(fd);
    std::vector<uint8_t> bytes;
    if (!readWholeFile(path, bytes).ok()) return readFailure(name, "read error");
    return read3ds(bytes, name, options);
  }
  // A regular file is read on demand (reader/byte_source.h): the chunk headers the walk visits,
  // the chunks it decodes, and arrays straight into their vectors. A read that decodes the meshes
  // of a large file fills about its size of fresh heap: make those pages cheap first (core/heap.h).
  if (options.meshes && st.st_size >= (off_t{8} << 20)) prefaultHeap(static_cast<size_t>(st.st_size));
  ReadResult r;
  r.diagnostics = Diagnostics(name);
  ByteSource src(fd, static_cast<uint64_t>(st.st_size));
  FileReader reader(src, r, options);
  reader.run();
  reader.finish();
  ::close(fd);
  if (src.failed()) return readFailure(name, "read error");
  return r;
}

}  // namespace p3ds
