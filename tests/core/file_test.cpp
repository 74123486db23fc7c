// core/file: whole-file reads of regular files, pipes and the failures a caller must phrase.
#include "core/file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include "temp_dir.h"

namespace fs = std::filesystem;

namespace p3ds {
namespace {

using test::TempDir;

std::vector<uint8_t> pattern(size_t n) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>((i * 131u + 7u) >> 3);
  return v;
}

void writeBytes(const fs::path& p, const std::vector<uint8_t>& v) {
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size()));
}

// Reads the bytes a writer thread pushes through a pipe, through the path /dev/fd/N.
FileStatus readFromPipe(const std::vector<uint8_t>& sent, std::vector<uint8_t>& out, uint64_t max_bytes) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  std::thread writer([&] {
    size_t done = 0;
    while (done < sent.size()) {
      const ssize_t n = ::write(fds[1], sent.data() + done, sent.size() - done);
      if (n <= 0) break;  // the reader stopped early (EPIPE is ignored below)
      done += static_cast<size_t>(n);
    }
    ::close(fds[1]);
  });
  const FileStatus s = readWholeFile("/dev/fd/" + std::to_string(fds[0]), out, max_bytes);
  ::close(fds[0]);
  writer.join();
  return s;
}

TEST(File, RegularFileWhole) {
  TempDir d("file_regular");
  const auto bytes = pattern(300001);
  writeBytes(d.root / "a.bin", bytes);
  std::vector<uint8_t> out{1, 2, 3};
  const FileStatus s = readWholeFile(d.root / "a.bin", out);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.size, bytes.size());
  EXPECT_EQ(out, bytes);
}

TEST(File, EmptyFileIsEmpty) {
  TempDir d("file_empty");
  writeBytes(d.root / "e", {});
  std::vector<uint8_t> out{9};
  ASSERT_TRUE(readWholeFile(d.root / "e", out).ok());
  EXPECT_TRUE(out.empty());
}

TEST(File, MissingFile) {
  TempDir d("file_missing");
  std::vector<uint8_t> out{9};
  const FileStatus s = readWholeFile(d.root / "none", out);
  EXPECT_EQ(s.kind, FileStatus::Kind::NoSuchFile);
  EXPECT_EQ(s.sys_errno, ENOENT);
  EXPECT_TRUE(out.empty());
  std::string why;
  EXPECT_FALSE(readFile(d.root / "none", out, why));
  EXPECT_EQ(why, std::string("cannot open: ") + std::strerror(ENOENT));
}

TEST(File, PathThroughAFileCannotOpen) {
  TempDir d("file_through");
  writeBytes(d.root / "f", pattern(4));
  std::vector<uint8_t> out;
  const FileStatus s = readWholeFile(d.root / "f" / "x", out);
  EXPECT_EQ(s.kind, FileStatus::Kind::CannotOpen);
  EXPECT_EQ(s.sys_errno, ENOTDIR);
}

TEST(File, DirectoryIsRefused) {
  TempDir d("file_dir");
  std::vector<uint8_t> out;
  EXPECT_EQ(readWholeFile(d.root, out).kind, FileStatus::Kind::IsDirectory);
  std::string why;
  EXPECT_FALSE(readFile(d.root, out, why));
  EXPECT_EQ(why, "is a directory");
}

TEST(File, LimitOnARegularFile) {
  TempDir d("file_limit");
  writeBytes(d.root / "a", pattern(100));
  std::vector<uint8_t> out;
  EXPECT_TRUE(readWholeFile(d.root / "a", out, 100).ok());
  EXPECT_EQ(out.size(), 100u);
  const FileStatus s = readWholeFile(d.root / "a", out, 99);
  EXPECT_EQ(s.kind, FileStatus::Kind::TooLarge);
  EXPECT_EQ(s.size, 100u);
  EXPECT_TRUE(out.empty());
  std::string why;
  EXPECT_FALSE(readFile(d.root / "a", out, why, 99));
  EXPECT_EQ(why, "file of 100 bytes is larger than the limit of 99");
}

TEST(File, PipeIsReadToItsEnd) {
  std::signal(SIGPIPE, SIG_IGN);
  const auto sent = pattern(200000);  // more than the first 64 KiB buffer: it must grow
  std::vector<uint8_t> out;
  const FileStatus s = readFromPipe(sent, out, UINT64_MAX);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(out, sent);
}

TEST(File, LimitOnAPipe) {
  std::signal(SIGPIPE, SIG_IGN);
  const auto sent = pattern(70000);
  std::vector<uint8_t> out;
  EXPECT_TRUE(readFromPipe(sent, out, 70000).ok());  // exactly at the limit
  EXPECT_EQ(out, sent);
  const FileStatus s = readFromPipe(sent, out, 69999);
  EXPECT_EQ(s.kind, FileStatus::Kind::TooLarge);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace p3ds
