#include "converters/3ds2gltf/convert.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>

#include "core/paths.h"
#include "reader/reader.h"
#include "schema/raw_json.h"

namespace fs = std::filesystem;

namespace p3ds {

namespace {

// The input's bytes with open/fstat/read: the reader's own read3dsFile goes through an
// std::ifstream, whose first use (filebuf, locale facets, three seeks) cost ~0.35 ms of a
// ~1.4 ms conversion of a 5 KB file; this is one open, one fstat, one read. Same messages as
// read3dsFile for a folder, a missing or unreadable file.
bool readInput(const fs::path& in, std::vector<uint8_t>& bytes, std::string& why) {
  const int fd = ::open(in.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    why = errno == ENOENT ? "no such file" : errno == EISDIR ? "is a directory, not a 3DS file" : "cannot open the file for reading";
    return false;
  }
  struct stat st {};
  bool ok = ::fstat(fd, &st) == 0;
  if (ok && S_ISDIR(st.st_mode)) {
    ::close(fd);
    why = "is a directory, not a 3DS file";
    return false;
  }
  if (ok && S_ISREG(st.st_mode)) bytes.resize(static_cast<size_t>(st.st_size));
  size_t got = 0;
  // Regular files: exactly st_size bytes (a read of 0 before that is an error); anything else
  // (a pipe): until end of file.
  for (;;) {
    if (got == bytes.size()) {
      if (S_ISREG(st.st_mode)) break;
      bytes.resize(std::max<size_t>(bytes.size() * 2, 1 << 16));
    }
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ok = false;
      break;
    }
    if (n == 0) {
      if (S_ISREG(st.st_mode)) ok = false;
      break;
    }
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  bytes.resize(got);
  if (!ok) why = "read error";
  return ok;
}

}  // namespace

ConvertResult convertFile(const fs::path& in, const fs::path& out, const ConvertOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ConvertResult r;
  r.diagnostics.setFile(in.string());
  std::vector<uint8_t> bytes;
  std::string why;
  ReadResult rr;
  if (readInput(in, bytes, why)) {
    rr = read3ds(bytes, in.string());
  } else {
    rr.diagnostics = Diagnostics(in.string());
    rr.diagnostics.error("", why);
  }
  r.diagnostics.append(rr.diagnostics);
  if (!rr.ok) {
    r.code = kExitBadInput;
    r.error = rr.diagnostics.items().empty() ? in.string() + ": not a 3DS or MLI file"
                                             : rr.diagnostics.items().back().str();
    return r;
  }
  Diagnostics d(in.string());
  From3dsResult fr = sceneFrom3ds(rr.file, d);
  fr.scene.source_dir = in.parent_path().string();
  r.scene_stats = fr.stats;

  std::vector<nlohmann::json> source;
  source.reserve(fr.material_source.size());
  for (int i : fr.material_source)
    source.push_back(i >= 0 ? rawMaterialToJson(rr.file.materials[static_cast<size_t>(i)]) : nlohmann::json());

  GltfOptions go;
  std::string ext = out.extension().string();
  go.binary = equalsNoCase(ext, ".glb");
  go.pretty = options.pretty;
  go.texture_folders.push_back(in.parent_path().empty() ? fs::path(".") : in.parent_path());
  for (const fs::path& p : options.texture_paths) go.texture_folders.push_back(p);
  go.texture_tree = options.texture_tree;
  go.inputs.push_back(in);
  GltfWriteResult wr = writeGltf(fr.scene, source, out, go, d);
  r.diagnostics.append(d);
  r.gltf_stats = wr.stats;
  if (!wr.ok) {
    r.code = wr.code;
    r.error = wr.error;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace p3ds
