#pragma once
// 3ds2gltf's tree mode: every .3ds / .mli below a folder converted into the same layout below
// the output folder, files in parallel, carrying on past bad files (docs/CLI.md, docs/SCALE.md).
//
// The walk is streamed: folders are listed one at a time (each listing sorted by name) and
// files are handed to the worker threads as the walk reaches them, so memory grows with the
// largest single folder and the depth of the tree, not with the number of files; results are
// kept as counters (and the failed files' one-line errors).
//
// Output names: IN/a/b.3ds → OUT/a/b.gltf (or .glb). Two inputs of one folder whose names differ
// only in case or extension ("b.3ds" and "b.mli") would collide: the first in name order keeps
// the short name, the others keep their full name ("b.mli.gltf"). Decided from the folder's whole
// listing, so it does not depend on the shard.
//
// Shards: --shard K/N converts the files whose shard key is K, the key being the FNV-1a 64-bit
// hash of the file's path relative to IN (UTF-8, '/' between components, as listed by the file
// system) modulo N. The N shards are disjoint, cover the tree, and are the same on any machine
// and any run, so any job runner can split a tree among N processes and the union of their
// output folders is the one-shot tree's output.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "converters/3ds2gltf/convert.h"

namespace p3ds {

struct TreeOptions {
  std::filesystem::path in, out;
  ConvertOptions conv;
  bool glb = false;
  bool list = false;  // print the inputs this run would convert (one per line on stdout), convert none
  bool verbose = false, quiet = false;
  int jobs = 0;  // threads (core/parallel.h resolveThreads: 0 is every core)
  uint64_t shard = 0, shards = 1;
};

// FNV-1a, 64 bits (offset basis 14695981039346656037, prime 1099511628211).
uint64_t fnv1a64(std::string_view bytes);

// "K/N" with 0 ≤ K < N, N ≥ 1 (decimal); false when malformed.
bool parseShard(std::string_view text, uint64_t& k, uint64_t& n);

// Per-file reporting in verbose mode (the caller's formatting of diagnostics and statistics).
using TreeFileReport = std::function<void(const std::filesystem::path& in, const std::filesystem::path& out,
                                          const ConvertResult& r)>;

// Runs tree mode; returns the exit code (0 ok, 2 any file failed or none found, 4 output folder
// not created). Prints a progress bar (stderr a terminal, not quiet), the failed files and a
// summary line.
int convertTree(const TreeOptions& options, const TreeFileReport& report = {});

}  // namespace p3ds
