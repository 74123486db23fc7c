// 3ds2gltf tree mode split into shards (docs/SCALE.md): four `--shard K/4` processes, run at the
// same time into four output folders, must give exactly the one-shot tree's output — the same
// set of files, byte for byte — and `--list` must name exactly the files of each shard, the
// shard of a file being FNV-1a 64 of its relative path modulo N (computed here independently).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "gltf/fixtures.h"

namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// Runs the commands at the same time (each through popen, all started before any is read);
// returns each one's exit code and output (stdout and stderr).
std::vector<std::pair<int, std::string>> runAll(const std::vector<std::string>& args) {
  std::vector<FILE*> pipes;
  for (const std::string& a : args) {
    const std::string cmd = std::string("'") + P3DS_3DS2GLTF_EXE + "' " + a + " 2>&1";
    pipes.push_back(popen(cmd.c_str(), "r"));
  }
  std::vector<std::pair<int, std::string>> res;
  for (FILE* p : pipes) {
    std::string out;
    if (!p) {
      res.emplace_back(-1, out);
      continue;
    }
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    const int st = pclose(p);
    res.emplace_back(WIFEXITED(st) ? WEXITSTATUS(st) : -1, out);
  }
  return res;
}

std::string slurp(const fs::path& p) {
  std::string s;
  FILE* f = std::fopen(p.c_str(), "rb");
  if (!f) return s;
  char buf[65536];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  std::fclose(f);
  return s;
}

// Every file below dir: relative path ('/' separators) → contents.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).generic_string()] = slurp(e.path());
  return m;
}

// FNV-1a 64 (Fowler, Noll, Vo): offset basis 0xcbf29ce484222325, prime 0x100000001b3.
uint64_t fnv(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

class Shards : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("p3ds_shard_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    // The fixtures at three depths, and names that differ only in case and extension (whose
    // output names depend on the folder's whole listing, not on the shard).
    const fs::path in = dir_ / "in";
    p3ds::fixtures::writeFixtures(in);
    p3ds::fixtures::writeFixtures(in / "sub");
    p3ds::fixtures::writeFixtures(in / "sub" / "deeper folder");
    const auto quad = p3ds::w3ds::write3ds(p3ds::fixtures::quad());
    fs::create_directories(in / "names");
    for (const char* name : {"Dup.3ds", "dup.3DS", "dup.mli", "b.3ds", "B.3ds"})
      p3ds::fixtures::writeBytes(in / "names" / name, quad);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Shards, FourShardsInFourProcessesGiveTheOneShotTree) {
  const fs::path in = dir_ / "in";
  auto one = runAll({"-q -j 2 " + q(in) + " -o " + q(dir_ / "one")});
  ASSERT_EQ(one[0].first, 0) << one[0].second;
  std::vector<std::string> shard_args;
  for (int k = 0; k < 4; ++k)
    shard_args.push_back("-q -j 1 --shard " + std::to_string(k) + "/4 " + q(in) + " -o " +
                         q(dir_ / ("shard" + std::to_string(k))));
  const auto shards = runAll(shard_args);
  const auto expected = tree(dir_ / "one");
  ASSERT_GT(expected.size(), 40u);
  std::map<std::string, std::string> merged;
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(shards[static_cast<size_t>(k)].first, 0) << shards[static_cast<size_t>(k)].second;
    const fs::path out = dir_ / ("shard" + std::to_string(k));
    if (!fs::exists(out)) continue;
    const auto part = tree(out);
    EXPECT_FALSE(part.empty()) << "shard " << k << " converted nothing";
    for (const auto& [rel, bytes] : part)
      EXPECT_TRUE(merged.emplace(rel, bytes).second) << rel << " written by two shards";
  }
  ASSERT_EQ(merged.size(), expected.size());
  for (const auto& [rel, bytes] : expected) {
    auto it = merged.find(rel);
    ASSERT_NE(it, merged.end()) << rel << " missing from the shards' union";
    EXPECT_TRUE(it->second == bytes) << rel << " differs from the one-shot output";
  }
  // The case and extension collisions got distinct names.
  for (const char* name :
       {"names/Dup.gltf", "names/dup.3DS.gltf", "names/dup.mli.gltf", "names/B.gltf", "names/b.3ds.gltf"})
    EXPECT_EQ(expected.count(name), 1u) << name;
}

TEST_F(Shards, ListNamesExactlyTheFilesOfEachShard) {
  const fs::path in = dir_ / "in";
  std::vector<std::string> args = {"-q --list " + q(in) + " -o " + q(dir_ / "unused")};
  for (int k = 0; k < 4; ++k)
    args.push_back("-q --list --shard " + std::to_string(k) + "/4 " + q(in) + " -o " + q(dir_ / "unused"));
  const auto res = runAll(args);
  auto lines = [](const std::string& s) {
    std::vector<std::string> v;
    std::istringstream is(s);
    for (std::string l; std::getline(is, l);) v.push_back(l);
    return v;
  };
  ASSERT_EQ(res[0].first, 0) << res[0].second;
  const std::vector<std::string> all = lines(res[0].second);
  std::set<std::string> all_set(all.begin(), all.end());
  ASSERT_EQ(all_set.size(), all.size());
  size_t inputs = 0;
  for (const auto& e : fs::recursive_directory_iterator(in)) {
    const std::string ext = e.path().extension().string();
    inputs += e.is_regular_file() && (ext == ".3ds" || ext == ".3DS" || ext == ".mli");
  }
  EXPECT_EQ(all.size(), inputs);
  std::set<std::string> seen;
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(res[static_cast<size_t>(k) + 1].first, 0) << res[static_cast<size_t>(k) + 1].second;
    for (const std::string& l : lines(res[static_cast<size_t>(k) + 1].second)) {
      EXPECT_TRUE(all_set.count(l)) << l;
      EXPECT_TRUE(seen.insert(l).second) << l << " listed by two shards";
      const std::string rel = fs::relative(fs::path(l), in).generic_string();
      EXPECT_EQ(fnv(rel) % 4, static_cast<uint64_t>(k)) << rel;
    }
  }
  EXPECT_EQ(seen, all_set);
  EXPECT_FALSE(fs::exists(dir_ / "unused"));  // --list writes nothing
}

TEST_F(Shards, MalformedShardIsAUsageError) {
  const fs::path in = dir_ / "in";
  for (const char* s : {"4/4", "1/0", "a/4", "1", "/4", "1/", "-1/4"}) {
    const auto r = runAll({"--shard " + std::string(s) + " " + q(in) + " -o " + q(dir_ / "o")});
    EXPECT_EQ(r[0].first, 1) << s << ": " << r[0].second;
  }
  const auto f = runAll({"--shard 0/2 " + q(in / "quad.3ds") + " -o " + q(dir_ / "o.gltf")});
  EXPECT_EQ(f[0].first, 1) << f[0].second;  // shards are for folders
}

}  // namespace
