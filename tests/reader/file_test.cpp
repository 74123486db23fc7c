// read3dsFile: the bytes on disk give what read3ds gives for the same bytes; a path that is no
// readable file gives ok = false and one error naming the file.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fixtures.h"

namespace fs = std::filesystem;

namespace p3ds::test {
namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    std::string t = (fs::temp_directory_path() / "p3ds-read3ds-XXXXXX").string();
    path = ::mkdtemp(t.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

void expectOneError(const ReadResult& r, const std::string& file, const std::string& message) {
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.items().size(), 1u) << allDiagnostics(r.diagnostics);
  const Diagnostic& d = r.diagnostics.items()[0];
  EXPECT_EQ(d.severity, Severity::Error);
  EXPECT_EQ(d.file, file);
  EXPECT_EQ(d.message, message);
}

TEST(ReaderFile, SameAsInMemory) {
  TempDir d;
  const auto bytes = oneMaterial([](w3ds::ChunkWriter& w) {
    w.stringChunk(chunk::MAT_NAME, "disk");
    w.intPercent(chunk::MAT_SHININESS, 37);
  });
  std::ofstream(d.path / "m.3ds", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const ReadResult r = read3dsFile(d.path / "m.3ds");
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.items().empty()) << allDiagnostics(r.diagnostics);
  EXPECT_EQ(r.diagnostics.file(), (d.path / "m.3ds").string());
  ASSERT_EQ(r.file.materials.size(), 1u);
  EXPECT_EQ(r.file.materials[0].name, "disk");
  ASSERT_TRUE(r.file.materials[0].shininess);
  EXPECT_EQ(r.file.materials[0].shininess->int_value, 37);
}

TEST(ReaderFile, MissingFile) {
  TempDir d;
  const fs::path p = d.path / "none.3ds";
  expectOneError(read3dsFile(p), p.string(), "no such file");
}

TEST(ReaderFile, PathThroughAFileIsMissing) {
  TempDir d;
  std::ofstream(d.path / "f") << "x";
  const fs::path p = d.path / "f" / "x.3ds";
  expectOneError(read3dsFile(p), p.string(), "no such file");
}

TEST(ReaderFile, Directory) {
  TempDir d;
  expectOneError(read3dsFile(d.path), d.path.string(), "is a directory, not a 3DS file");
}

}  // namespace
}  // namespace p3ds::test
