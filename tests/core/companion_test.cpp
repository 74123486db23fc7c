// companionCandidates: the variable alone when set, else the installed layout, the library
// folder and the executable's own folder (all beside the running test binary), then the build tree.
#include "core/companion.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace p3ds {
namespace {

namespace fs = std::filesystem;

TEST(Companion, TheVariableIsTheOnlyPlaceWhenSet) {
  ::setenv("P3DS_COMPANION_TEST", "/somewhere/helper", 1);
  const auto c = companionCandidates("P3DS_COMPANION_TEST", "helper", "../lib/x", "/build/dir");
  ::unsetenv("P3DS_COMPANION_TEST");
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0], fs::path("/somewhere/helper"));
}

TEST(Companion, BesideTheExecutableThenTheBuildTree) {
  ::setenv("P3DS_COMPANION_TEST", "", 1);  // empty counts as unset
  const fs::path exe = fs::canonical("/proc/self/exe");
  EXPECT_EQ(executableDir(), exe.parent_path());
  const auto c = companionCandidates("P3DS_COMPANION_TEST", "helper", "../lib/x", "/build/dir");
  ::unsetenv("P3DS_COMPANION_TEST");
  const fs::path d = exe.parent_path();
  const std::vector<fs::path> want = {d / "../lib/x" / "helper", d / "../lib/phong3ds" / "helper",
                                      d / "helper", fs::path("/build/dir") / "helper"};
  EXPECT_EQ(c, want);
  const auto bare = companionCandidates("P3DS_COMPANION_TEST", "helper", nullptr, nullptr);
  EXPECT_EQ(bare, std::vector<fs::path>(want.begin() + 1, want.begin() + 3));
}

}  // namespace
}  // namespace p3ds
