#pragma once
// Inputs for the mutation test and the fuzzers' seed corpus:
//  - fixtures written with writer3ds (no dependence on ../shared): a full scene touching every
//    chunk kind the reader decodes, a material library, and hand-made malformed files
//    (zero-length child, overrunning child, trailing garbage, truncation, 100-character names);
//  - the real files of the corpus (P3DS_CORPUS_DIR), when present.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace p3ds::fuzz {

struct Seed {
  std::string name;  // "fixture:full_scene" or the corpus-relative path
  std::vector<uint8_t> bytes;
};

std::vector<Seed> writerFixtures();
// Every *.3ds / *.3DS / *.mli file under dir (recursively, sorted by path, so the order and
// hence the mutants are deterministic), up to max_bytes each. Missing dir: empty.
std::vector<Seed> corpusFiles(const std::filesystem::path& dir, size_t max_bytes = size_t{4} << 20);

}  // namespace p3ds::fuzz
