// The main() of every GoogleTest binary of the project (p3ds::test_main).
//
// Built with P3DS_REQUIRE_ALL_TESTS (the CMake option P3DS_REQUIRE_CORPUS, which CI sets), a
// skipped test fails: a test that needs the corpus, a Node module, a tool or a built program
// and does not find it reports a failure naming what it missed, so a run without them cannot
// pass. The listener turns the skip into a failure before the result printer sees the test
// end, so the output says FAILED (CTest's skip pattern for GoogleTest, "[  SKIPPED ]", does not
// appear) and the process exits non-zero.
#include <gtest/gtest.h>

#include <string>

#ifndef P3DS_REQUIRE_ALL_TESTS
#define P3DS_REQUIRE_ALL_TESTS 0
#endif

namespace {

class SkipIsFailure : public ::testing::EmptyTestEventListener {
 public:
  void OnTestEnd(const ::testing::TestInfo& info) override {
    const ::testing::TestResult* result = info.result();
    if (result == nullptr || !result->Skipped()) return;
    std::string why;
    for (int i = 0; i < result->total_part_count(); ++i) {
      const ::testing::TestPartResult& part = result->GetTestPartResult(i);
      if (part.skipped()) why += part.message();
    }
    ADD_FAILURE() << "skipped, but this build requires every test to run (P3DS_REQUIRE_CORPUS=ON): "
                  << (why.empty() ? std::string("no reason given") : why);
  }
};

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (P3DS_REQUIRE_ALL_TESTS) {
    // Appended after the default printer: end events reach the listeners in reverse order, so
    // this one runs first.
    ::testing::UnitTest::GetInstance()->listeners().Append(new SkipIsFailure);
  }
  const int rc = RUN_ALL_TESTS();
  // A skip the listener could not reach (a whole suite or environment skipped) still fails.
  if (P3DS_REQUIRE_ALL_TESTS && ::testing::UnitTest::GetInstance()->skipped_test_count() > 0) return 1;
  return rc;
}
