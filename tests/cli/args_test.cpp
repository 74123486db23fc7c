// The command-line layer both programs share (cli/args.h), in process: option values, the
// integer parser's whole-string and range rules, the usage line, and how diagnostics print.
#include "cli/args.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <string>
#include <vector>

namespace p3ds::cli {
namespace {

TEST(Args, NextArgTakesTheFollowingArgumentOnly) {
  const std::vector<std::string> args = {"-o", "out.png", "-j"};
  size_t i = 0;
  std::string v;
  ASSERT_TRUE(nextArg(args, i, v));
  EXPECT_EQ(v, "out.png");
  EXPECT_EQ(i, 1u);
  i = 2;
  v = "unchanged";
  EXPECT_FALSE(nextArg(args, i, v));
  EXPECT_EQ(i, 2u);
  EXPECT_EQ(v, "unchanged");
}

TEST(Args, ParseIntIsTheWholeStringInRange) {
  int out = 7;
  EXPECT_TRUE(parseInt("42", 1, 100, out));
  EXPECT_EQ(out, 42);
  EXPECT_TRUE(parseInt("-5", -10, 10, out));
  EXPECT_EQ(out, -5);
  EXPECT_TRUE(parseInt("1", 1, 1, out));
  EXPECT_TRUE(parseInt("2147483647", 1, INT_MAX, out));
  EXPECT_EQ(out, INT_MAX);
  out = 7;
  for (const char* bad : {"", " 4", "4 ", "+4", "4x", "x4", "0x10", "4.0", "1e3", "0", "101", "2147483648",
                          "99999999999999999999999"}) {
    EXPECT_FALSE(parseInt(bad, 1, 100, out)) << bad;
    EXPECT_EQ(out, 7) << bad;  // untouched on failure
  }
  EXPECT_FALSE(parseInt("2147483648", 1, INT_MAX, out));
}

// Runs f with stderr captured into a temporary file; returns what it printed.
template <class F>
std::string captureStderr(F f) {
  std::fflush(stderr);
  FILE* tmp = std::tmpfile();
  const int saved = ::dup(2);
  ::dup2(::fileno(tmp), 2);
  f();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::rewind(tmp);
  std::string out;
  char buf[512];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, tmp)) > 0) out.append(buf, n);
  std::fclose(tmp);
  return out;
}

TEST(Args, UsageErrorIsOneLineNamingTheHelp) {
  int code = 0;
  const std::string text =
      captureStderr([&] { code = usageError("phong3ds render", "--spp needs an integer 1-4096"); });
  EXPECT_EQ(code, kExitUsage);
  EXPECT_EQ(text, "phong3ds render: --spp needs an integer 1-4096 (see 'phong3ds render --help')\n");
}

TEST(Args, DiagnosticsByStyle) {
  Diagnostics d("in.3ds");
  d.info("MAT_ENTRY[a]", "an info");
  d.warn("MAT_ENTRY[a]", "a warning");
  d.error("MAT_ENTRY[b]", "an error");
  for (int k = 0; k < 3; ++k) d.warn("", "w" + std::to_string(k));
  const std::string info = d.items()[0].str(), warn = d.items()[1].str(), err = d.items()[2].str();
  const std::string w0 = d.items()[3].str(), w1 = d.items()[4].str(), w2 = d.items()[5].str();

  DiagnosticsStyle plain;  // warnings and errors, every one, no prefix
  bool said = false;
  EXPECT_EQ(captureStderr([&] { said = printDiagnostics(d, plain, err); }),
            warn + "\nerror: " + err + "\n" + w0 + "\n" + w1 + "\n" + w2 + "\n");
  EXPECT_TRUE(said);
  EXPECT_EQ(captureStderr([&] { said = printDiagnostics(d, plain, "another error"); }).empty(), false);
  EXPECT_FALSE(said);

  DiagnosticsStyle quiet;
  quiet.quiet = true;
  quiet.prefix = "phong3ds dump: ";
  EXPECT_EQ(captureStderr([&] { printDiagnostics(d, quiet); }), "phong3ds dump: error: " + err + "\n");

  DiagnosticsStyle capped;  // info lines too, at most 2, then the count of the rest
  capped.info = true;
  capped.max_shown = 2;
  EXPECT_EQ(captureStderr([&] { printDiagnostics(d, capped); }),
            "info: " + info + "\n" + warn + "\nin.3ds: 4 more diagnostic(s) not shown (-v shows all)\n");
}

}  // namespace
}  // namespace p3ds::cli
