#pragma once
// A fresh folder for one test: named after the prefix, the process and the running test (so that
// parallel ctest runs never share one), removed with everything in it when the test ends.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace p3ds::test {

struct TestDir {
  std::filesystem::path dir;
  explicit TestDir(const std::string& prefix) {
    dir = std::filesystem::temp_directory_path() /
          (prefix + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
  }
  ~TestDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;
};

}  // namespace p3ds::test
