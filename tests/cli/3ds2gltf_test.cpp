// The 3ds2gltf command line (docs/CLI.md): help, version, usage errors, exit codes, tree mode.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gltf/fixtures.h"

namespace fs = std::filesystem;

namespace {

struct CliRun {
  int code;
  std::string out;  // stdout + stderr
};

CliRun run(const std::string& args) {
  std::string cmd = std::string("'") + P3DS_3DS2GLTF_EXE + "' " + args + " 2>&1";
  CliRun r{-1, {}};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int st = pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

class Cli3ds2gltf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("p3ds_cli_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    p3ds::fixtures::writeFixtures(dir_ / "in");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
  fs::path dir_;
};

TEST_F(Cli3ds2gltf, HelpAndVersion) {
  CliRun h = run("--help");
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("usage: 3ds2gltf"), std::string::npos);
  CliRun v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("3ds2gltf ", 0), 0u);
}

TEST_F(Cli3ds2gltf, UsageErrorsExit1) {
  EXPECT_EQ(run("").code, 1);
  EXPECT_EQ(run(q(dir_ / "in" / "quad.3ds")).code, 1);                               // no -o
  EXPECT_EQ(run(q(dir_ / "in" / "quad.3ds") + " -o " + q(dir_ / "x.obj")).code, 1);  // bad extension
  EXPECT_EQ(run("--frobnicate").code, 1);
}

TEST_F(Cli3ds2gltf, JobsIsARangeCheckedNumber) {
  // -j takes the whole argument as a decimal integer ≥ 1 (no trailing text, no overflow); every
  // refusal is the same one line, on stderr, exit 1, nothing written.
  const std::string in = q(dir_ / "in"), out = q(dir_ / "out");
  for (const char* bad : {"0", "-3", "4x", "x", "''", "99999999999", "2147483648"}) {
    SCOPED_TRACE(bad);
    CliRun r = run("-j " + std::string(bad) + " " + in + " -o " + out);
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.out, "3ds2gltf: -j needs a positive number (see '3ds2gltf --help')\n");
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  CliRun last = run(in + " -o " + out + " -j");
  EXPECT_EQ(last.code, 1);
  EXPECT_EQ(last.out, "3ds2gltf: -j needs a positive number (see '3ds2gltf --help')\n");
  CliRun ok = run("-j 2147483647 " + in + " -o " + out);
  EXPECT_EQ(ok.code, 0) << ok.out;
}

TEST_F(Cli3ds2gltf, HelpAndUsageTextsAreWordForWord) {
  CliRun h = run("--help");
  EXPECT_NE(
      h.out.find("\nusage: 3ds2gltf IN.3ds -o OUT.gltf|OUT.glb [options]\n"
                 "       3ds2gltf DIR -o OUTDIR [--glb] [--shard K/N] [--list] [options]\n"
                 "                                          (every .3ds/.mli below DIR, in parallel)\n"),
      std::string::npos)
      << h.out;
  EXPECT_NE(h.out.find("\n  -j N                tree mode: N files at a time (default: all cores)\n"),
            std::string::npos);
  EXPECT_NE(
      h.out.find("\n  --shard K/N         tree mode: only the K-th (0 <= K < N) of N disjoint parts of the "
                 "tree,\n"),
      std::string::npos);
  EXPECT_NE(
      h.out.find("\n  --list              tree mode: print the input files that would be converted, convert "
                 "none\n"),
      std::string::npos);
  EXPECT_NE(
      h.out.find("\nexit codes: 0 ok, 1 usage, 2 unreadable or invalid input (tree: any file failed), 4 "
                 "output not written\n"),
      std::string::npos);
  EXPECT_EQ(run("--frobnicate").out, "3ds2gltf: unknown option '--frobnicate' (see '3ds2gltf --help')\n");
  EXPECT_EQ(run("").out, "3ds2gltf: no input given (see '3ds2gltf --help')\n");
  EXPECT_EQ(run("a.3ds b.3ds").out, "3ds2gltf: exactly one input expected (see '3ds2gltf --help')\n");
  EXPECT_EQ(run("a.3ds -o").out, "3ds2gltf: -o needs a path (see '3ds2gltf --help')\n");
  EXPECT_NE(
      h.out.find("\n  --fps N             frames per second of the keyframer's animation (default 30)\n"),
      std::string::npos);
  for (const char* bad : {"0", "1001", "x", "30.5"})
    EXPECT_EQ(run(std::string("a.3ds -o b.gltf --fps ") + bad).out,
              "3ds2gltf: --fps needs a number of frames per second from 1 to 1000 (see '3ds2gltf --help')\n")
        << bad;
}

TEST_F(Cli3ds2gltf, MissingOrInvalidInputExit2) {
  CliRun r = run(q(dir_ / "nope.3ds") + " -o " + q(dir_ / "o.gltf"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("nope.3ds"), std::string::npos);
  p3ds::fixtures::writeBytes(dir_ / "in" / "bad.3ds", {1, 2, 3});
  EXPECT_EQ(run(q(dir_ / "in" / "bad.3ds") + " -o " + q(dir_ / "o.gltf")).code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "o.gltf"));
}

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST_F(Cli3ds2gltf, UnreadableInputIsOneErrorLine) {
  // An empty file and a file that is not 3DS: exactly one line, naming the file, with or without
  // -q (the reader's error is reported once, as the result).
  p3ds::fixtures::writeBytes(dir_ / "in" / "empty.3ds", {});
  p3ds::fixtures::writeBytes(dir_ / "in" / "text.3ds",
                             {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n'});
  for (const char* name : {"empty.3ds", "text.3ds"})
    for (const char* flag : {"-q ", ""}) {
      CliRun r = run(flag + q(dir_ / "in" / name) + " -o " + q(dir_ / "o.gltf"));
      EXPECT_EQ(r.code, 2) << name;
      EXPECT_EQ(lines(r.out), 1u) << name << " " << flag << ":\n" << r.out;
      EXPECT_EQ(r.out.rfind("error: ", 0), 0u) << r.out;
      EXPECT_NE(r.out.find(name), std::string::npos) << r.out;
      EXPECT_FALSE(fs::exists(dir_ / "o.gltf"));
    }
}

TEST_F(Cli3ds2gltf, TreeModeWithMoreThreadsThanCores) {
  // Tree mode runs std::thread workers; the executable may be linked fully static, so check
  // that several threads really run and every output appears.
  CliRun r = run("-q -j 4 " + q(dir_ / "in") + " -o " + q(dir_ / "out"));
  EXPECT_EQ(r.code, 0) << r.out;
  size_t inputs = 0, outputs = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "in"))
    inputs += e.path().extension() == ".3ds" || e.path().extension() == ".mli";
  for (const auto& e : fs::directory_iterator(dir_ / "out")) outputs += e.path().extension() == ".gltf";
  EXPECT_GT(inputs, 3u);
  EXPECT_EQ(outputs, inputs);
  CliRun v = run("-j 4 " + q(dir_ / "in") + " -o " + q(dir_ / "out2"));
  EXPECT_NE(v.out.find("(4 threads)"), std::string::npos) << v.out;
}

TEST_F(Cli3ds2gltf, NeverOverwritesTheInput) {
  // An input named like a glTF, converted onto itself.
  fs::copy_file(dir_ / "in" / "quad.3ds", dir_ / "in" / "quad.glb");
  const auto before = fs::file_size(dir_ / "in" / "quad.glb");
  CliRun r = run(q(dir_ / "in" / "quad.glb") + " -o " + q(dir_ / "in" / "quad.glb"));
  EXPECT_EQ(r.code, 4);
  EXPECT_EQ(fs::file_size(dir_ / "in" / "quad.glb"), before);
}

TEST_F(Cli3ds2gltf, SingleFileQuietAndVerbose) {
  CliRun r = run("-q " + q(dir_ / "in" / "phong.3ds") + " -o " + q(dir_ / "out.glb"));
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, "");  // -q: warnings suppressed
  EXPECT_TRUE(fs::exists(dir_ / "out.glb"));
  CliRun v = run("-v " + q(dir_ / "in" / "quad.3ds") + " -o " + q(dir_ / "quad.gltf"));
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("1 materials, 1 meshes, 1 primitives, 2 triangles, 4 vertices"), std::string::npos)
      << v.out;
}

TEST_F(Cli3ds2gltf, TexturePathIsSearchedAfterTheModelFolder) {
  // "extra" is not a conventional texture folder name: only --texture-path makes it searched.
  fs::create_directories(dir_ / "extra");
  fs::rename(dir_ / "in" / "checkerboard.png", dir_ / "extra" / "CheckerBoard.png");
  CliRun without = run(q(dir_ / "in" / "phong.3ds") + " -o " + q(dir_ / "a.gltf"));
  EXPECT_EQ(without.code, 0);
  EXPECT_NE(without.out.find("CHECKERB.PNG' not found"), std::string::npos) << without.out;
  EXPECT_FALSE(fs::exists(dir_ / "CheckerBoard.png"));
  CliRun with = run(q(dir_ / "in" / "phong.3ds") + " -o " + q(dir_ / "b.gltf") + " --texture-path " +
                    q(dir_ / "extra"));
  EXPECT_EQ(with.code, 0);
  EXPECT_EQ(with.out.find("CHECKERB.PNG' not found"), std::string::npos) << with.out;
  EXPECT_TRUE(fs::exists(dir_ / "CheckerBoard.png"));  // copied next to the output
}

TEST_F(Cli3ds2gltf, TreeModeCarriesOnPastBadFilesAndExits2) {
  fs::create_directories(dir_ / "in" / "sub");
  fs::copy_file(dir_ / "in" / "quad.3ds", dir_ / "in" / "sub" / "QUAD2.3DS");
  p3ds::fixtures::writeBytes(dir_ / "in" / "sub" / "broken.3ds", {'n', 'o', 'p', 'e', '!', '!', '!', '!'});
  CliRun r = run(q(dir_ / "in") + " -o " + q(dir_ / "out"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("failed: "), std::string::npos);
  EXPECT_NE(r.out.find("broken.3ds"), std::string::npos);
  // Every fixture, the copied quad and the broken file; all but the broken one convert.
  const size_t files = p3ds::fixtures::all().size() + 2;
  EXPECT_NE(
      r.out.find(std::to_string(files - 1) + " of " + std::to_string(files) + " files converted, 1 failed"),
      std::string::npos)
      << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "quad.gltf"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "library.gltf"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "sub" / "QUAD2.gltf"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "sub" / "broken.gltf"));
  // All good: exit 0, .glb with --glb.
  fs::remove(dir_ / "in" / "sub" / "broken.3ds");
  CliRun g = run("-q --glb " + q(dir_ / "in") + " -o " + q(dir_ / "outglb"));
  EXPECT_EQ(g.code, 0) << g.out;
  EXPECT_TRUE(fs::exists(dir_ / "outglb" / "phong.glb"));
}

}  // namespace

namespace {

std::string fileText(const fs::path& p) {
  std::string s;
  if (FILE* f = std::fopen(p.c_str(), "rb")) {
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
  }
  return s;
}

}  // namespace

// --pbr fitted|formulas (docs/CLI.md) reaches the writer in single-file and tree mode: each mode
// gives the same file both ways, and the two modes differ (the fitted base colour and specular
// factors are not the formulas').
TEST_F(Cli3ds2gltf, PbrSwitchInSingleFileAndTreeMode) {
  CliRun h = run("--help");
  EXPECT_NE(h.out.find("\n  --pbr fitted|formulas\n"), std::string::npos) << h.out;
  for (const char* bad : {"", "fit", "Fitted"})
    EXPECT_EQ(run(std::string("a.3ds -o b.gltf --pbr '") + bad + "'").out,
              "3ds2gltf: --pbr needs 'fitted' or 'formulas' (see '3ds2gltf --help')\n")
        << bad;
  const std::string in = q(dir_ / "in");
  const std::string quad = q(dir_ / "in" / "quad.3ds");
  ASSERT_EQ(run(quad + " -o " + q(dir_ / "fitted.gltf")).code, 0);
  ASSERT_EQ(run(quad + " -o " + q(dir_ / "fitted2.gltf") + " --pbr fitted").code, 0);
  ASSERT_EQ(run(quad + " -o " + q(dir_ / "formulas.gltf") + " --pbr formulas").code, 0);
  ASSERT_EQ(run("-q " + in + " -o " + q(dir_ / "tree_fitted")).code, 0);
  ASSERT_EQ(run("-q --pbr formulas " + in + " -o " + q(dir_ / "tree_formulas")).code, 0);
  const std::string fitted = fileText(dir_ / "fitted.gltf"), formulas = fileText(dir_ / "formulas.gltf");
  ASSERT_FALSE(fitted.empty());
  EXPECT_NE(fitted, formulas);
  // The .bin's name is the output's: compare the materials' part.
  auto materials = [](const std::string& s) {
    const size_t a = s.find("\"materials\"");
    return a == std::string::npos ? std::string() : s.substr(a, s.find("\"meshes\"", a) - a);
  };
  EXPECT_EQ(materials(fileText(dir_ / "fitted2.gltf")), materials(fitted));
  EXPECT_EQ(materials(fileText(dir_ / "tree_fitted" / "quad.gltf")), materials(fitted));
  EXPECT_EQ(materials(fileText(dir_ / "tree_formulas" / "quad.gltf")), materials(formulas));
  EXPECT_NE(materials(fitted), materials(formulas));
}
