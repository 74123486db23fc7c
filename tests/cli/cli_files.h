#pragma once
// What the command-line tests of `phong3ds` share: running it with its output and errors in files,
// and reading what it wrote back (a text file whole, a PNG as an image). Failures are test
// failures (EXPECT) of the calling test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/file.h"
#include "image/image.h"

namespace p3ds::test {

// `phong3ds ARGS >OUT 2>ERR` through the shell; its exit status, or −1 if it did not exit.
inline int runPhong3ds(const std::string& args, const std::filesystem::path& out,
                       const std::filesystem::path& err) {
  const std::string cmd =
      std::string(P3DS_PHONG3DS_EXE) + " " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline std::string fileText(const std::filesystem::path& p) {
  std::vector<uint8_t> bytes;
  std::string err;
  EXPECT_TRUE(readFile(p, bytes, err)) << err;
  return std::string(bytes.begin(), bytes.end());
}

inline ImageF pngFile(const std::filesystem::path& p) {
  std::vector<uint8_t> bytes;
  std::string err;
  ImageF img;
  EXPECT_TRUE(readFile(p, bytes, err)) << err;
  EXPECT_EQ(decodePng(bytes, img, nullptr), "") << p;
  return img;
}

}  // namespace p3ds::test
