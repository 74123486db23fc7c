// Mutation test, in-process half (tests/fuzz/README.md, "Mutation test").
// Deterministic mutants (mutate.h, fixed seeds) of the writer3ds fixtures and the corpus files
// go through the same library calls as `phong3ds dump` and `3ds2gltf` (pipeline.h). Each must
// finish within a time bound and keep every invariant. The other half runs mutants through the
// real executables (mutation_exec.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <map>

#include "mutate.h"
#include "pipeline.h"
#include "seeds.h"

namespace {
using p3ds::fuzz::Seed;

// Mutants in this half; with the executables' share (P3DS_MUTATION_EXEC_COUNT in the CMake file)
// the total is above 10 000.
constexpr size_t kInProcessMutants = 12000;
// Wall-clock bound for one mutant through both pipelines. The largest corpus file reads in a
// few ms in a release build; sanitizers make it ~20× slower. A hang would blow this at once.
constexpr double kPerMutantSeconds = 5.0;
// Mutants of one input are limited by its size so big files don't dominate the run time.
size_t mutantsFor(const Seed& s, size_t base) {
  if (s.bytes.size() > (size_t{512} << 10)) return base / 40 + 1;
  if (s.bytes.size() > (size_t{64} << 10)) return base / 8 + 1;
  return base;
}

// A violation with its numbers and quoted names blanked, to group the failures by kind.
std::string category(const std::string& v) {
  std::string out;
  bool quoted = false, hex = false;
  for (size_t i = 0; i < v.size(); ++i) {
    const char c = v[i];
    const bool digit = c >= '0' && c <= '9';
    if (c == '\'') {
      quoted = !quoted;
      out += c;
    } else if (quoted) {
      continue;
    } else if (digit || (hex && std::isxdigit(static_cast<unsigned char>(c)))) {
      if (c == '0' && i + 1 < v.size() && v[i + 1] == 'x') {
        hex = true;
        ++i;
      }
      if (out.empty() || out.back() != '#') out += '#';
      continue;
    } else {
      out += c;
    }
    hex = false;
  }
  return out;
}

std::vector<Seed> allSeeds() {
  std::vector<Seed> seeds = p3ds::fuzz::writerFixtures();
  auto corpus = p3ds::fuzz::corpusFiles(P3DS_CORPUS_DIR);
  seeds.insert(seeds.end(), corpus.begin(), corpus.end());
  return seeds;
}

TEST(MutationInProcess, TwelveThousandMutantsKeepEveryInvariant) {
  const auto seeds = allSeeds();
  ASSERT_FALSE(seeds.empty());
  // Spread kInProcessMutants over the seeds, weighting small inputs fully.
  size_t weight = 0;
  for (const auto& s : seeds) weight += mutantsFor(s, 1000);
  const size_t per_seed = std::max<size_t>(1, kInProcessMutants * 1000 / weight);
  size_t total = 0, recognised = 0, failures = 0, converted = 0;
  std::map<std::string, size_t> by_kind;
  std::map<std::string, std::pair<size_t, std::string>> kinds;  // violation category → count, first example
  double worst = 0;
  std::string worst_name;
  const auto t0 = std::chrono::steady_clock::now();
  for (size_t si = 0; si < seeds.size(); ++si) {
    const Seed& seed = seeds[si];
    const size_t n = mutantsFor(seed, per_seed);
    for (size_t k = 0; k < n; ++k) {
      const uint64_t mseed = (uint64_t{si} << 32) ^ k ^ 0x3D5u;
      p3ds::fuzz::Mutant m = p3ds::fuzz::mutate(seed.bytes, mseed);
      const auto a = std::chrono::steady_clock::now();
      auto d = p3ds::fuzz::dumpPipeline(m.bytes, "mutant.3ds");
      // convertFile writes files: every 8th mutant (1 500 of 12 000) goes all the way.
      auto g = p3ds::fuzz::gltfPipeline(m.bytes, "mutant.3ds", k % 8 == 0);
      converted += k % 8 == 0 ? 1 : 0;
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      ++total;
      recognised += d.ok ? 1 : 0;
      for (auto kind : m.applied) ++by_kind[p3ds::fuzz::mutationKindName(kind)];
      if (sec > worst) {
        worst = sec;
        worst_name = seed.name + " seed " + std::to_string(mseed);
      }
      EXPECT_LT(sec, kPerMutantSeconds)
          << seed.name << " mutant seed " << mseed << " (" << m.describe() << ")";
      std::vector<std::string> v = d.violations;
      v.insert(v.end(), g.violations.begin(), g.violations.end());
      for (const auto& s : v) {
        auto& [count, example] = kinds[category(s)];
        if (count++ == 0)
          example = seed.name + " mutant seed " + std::to_string(mseed) + " (" + m.describe() + "): " + s;
      }
      if (!v.empty()) ++failures;
    }
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[mutation] %zu in-process mutants of %zu inputs through %s in %.1f s (%zu recognised as 3DS, "
      "%zu through convertFile); slowest %.3f s (%s); %zu with broken invariants\n",
      total, seeds.size(), p3ds::fuzz::pipelineStages().c_str(), elapsed, recognised, converted, worst,
      worst_name.c_str(), failures);
  for (const auto& [k, c] : by_kind) std::printf("[mutation]   %-12s %zu\n", k.c_str(), c);
  for (const auto& [cat, ce] : kinds)
    ADD_FAILURE() << ce.first << " mutants: " << cat << "\n  first: " << ce.second;
  EXPECT_GE(total, kInProcessMutants * 9 / 10);
  EXPECT_EQ(failures, 0u);
}

// Every prefix of each small fixture (meshoptimizer's truncation sweep): the cheapest complete
// search over one kind of damage.
TEST(MutationInProcess, EveryTruncationOfTheFixturesKeepsEveryInvariant) {
  size_t n = 0;
  for (const auto& seed : p3ds::fuzz::writerFixtures()) {
    if (seed.bytes.size() > 8192) continue;
    for (size_t len = 0; len <= seed.bytes.size(); ++len) {
      std::span<const uint8_t> prefix(seed.bytes.data(), len);
      auto d = p3ds::fuzz::dumpPipeline(prefix, "prefix.3ds");
      auto g = p3ds::fuzz::gltfPipeline(prefix, "prefix.3ds", len % 64 == 0);
      ++n;
      if (!d.violations.empty() || !g.violations.empty()) {
        ADD_FAILURE() << seed.name << " truncated to " << len
                      << " bytes: " << (d.violations.empty() ? g.violations.front() : d.violations.front());
        return;
      }
      if (len >= 6) {
        EXPECT_TRUE(d.ok) << seed.name << " prefix " << len << ": a truncated 3DS is still a 3DS";
      }
    }
  }
  EXPECT_GT(n, 1000u);
}

// The mutator itself: deterministic, and each kind changes the bytes.
TEST(Mutator, SameSeedSameMutantAndEveryKindApplies) {
  const auto fixtures = p3ds::fuzz::writerFixtures();
  const auto& base = fixtures.front().bytes;
  for (uint64_t s = 0; s < 50; ++s)
    EXPECT_EQ(p3ds::fuzz::mutate(base, s).bytes, p3ds::fuzz::mutate(base, s).bytes);
  for (size_t k = 0; k < p3ds::fuzz::kMutationKindCount; ++k) {
    auto kind = static_cast<p3ds::fuzz::MutationKind>(k);
    size_t changed = 0;
    for (uint64_t s = 0; s < 20; ++s) {
      p3ds::fuzz::Rng rng(s);
      changed += p3ds::fuzz::mutateOnce(base, kind, rng) != base ? 1 : 0;
    }
    EXPECT_GE(changed, 15u) << p3ds::fuzz::mutationKindName(kind);
  }
  // The walk finds the fixture's nested chunks (root, MDATA, materials, maps, mesh arrays...).
  auto spans = p3ds::fuzz::walkChunks(base);
  EXPECT_GT(spans.size(), 100u);
  bool face_array = false, map_name = false;
  for (const auto& s : spans) {
    face_array |= s.id == 0x4120;
    map_name |= s.id == 0xA300;
  }
  EXPECT_TRUE(face_array);
  EXPECT_TRUE(map_name);
}

}  // namespace
