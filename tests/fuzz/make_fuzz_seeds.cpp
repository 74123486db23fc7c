// Writes the writer3ds fixtures of seeds.h into a folder, one file each
// (tests/fuzz/run_fuzz.sh seeds the fuzzers with them). Usage: make_fuzz_seeds OUT_DIR
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "seeds.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_fuzz_seeds OUT_DIR\n");
    return 1;
  }
  std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  size_t n = 0;
  for (const auto& s : p3ds::fuzz::writerFixtures()) {
    std::string name = s.name.substr(s.name.find(':') + 1) + ".3ds";
    std::ofstream out(dir / name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(s.bytes.data()), static_cast<std::streamsize>(s.bytes.size()));
    if (!out) {
      std::fprintf(stderr, "make_fuzz_seeds: cannot write %s\n", (dir / name).string().c_str());
      return 4;
    }
    ++n;
  }
  std::printf("%zu fixtures written to %s\n", n, dir.string().c_str());
  return 0;
}
