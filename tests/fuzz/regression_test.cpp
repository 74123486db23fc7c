// Crash regressions: every input a fuzzer or the mutation test ever broke the code with lives in
// tests/fuzz/regressions/<name>.3ds (or .json for the scene reader), named after the bug
// (tests/fuzz/README.md). Each is replayed through the same pipelines as the fuzz targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline.h"

namespace {
namespace fs = std::filesystem;

std::vector<uint8_t> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  return {s.begin(), s.end()};
}

// The committed inputs with this extension. The folder must be readable and hold some: a test
// that replays nothing must not pass.
std::vector<fs::path> regressionFiles(const std::string& ext) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(P3DS_FUZZ_REGRESSIONS_DIR, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ext) out.push_back(it->path());
  EXPECT_FALSE(ec) << P3DS_FUZZ_REGRESSIONS_DIR << ": " << ec.message();
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FuzzRegressions, EveryCommitted3dsCrasherReplaysCleanly) {
  const auto files = regressionFiles(".3ds");
  ASSERT_GE(files.size(), 3u) << "the .3ds regressions of " << P3DS_FUZZ_REGRESSIONS_DIR << " are missing";
  for (const auto& p : files) {
    const auto bytes = slurp(p);
    ASSERT_FALSE(bytes.empty()) << p;
    const std::string name = p.filename().string();
    auto d = p3ds::fuzz::dumpPipeline(bytes, name);
    auto g = p3ds::fuzz::gltfPipeline(bytes, name);
    for (const auto& v : d.violations) ADD_FAILURE() << name << ": " << v;
    for (const auto& v : g.violations) ADD_FAILURE() << name << ": " << v;
  }
}

}  // namespace

namespace {

// A material, object, group or map name that is not valid UTF-8 — any Latin-1 / code-page name of a
// 3D Studio era file, e.g. "Matériau" stored as 4D 61 74 E9 ... — must still give valid UTF-8 JSON
// (`phong3ds dump --json`, the source_3ds extras of 3ds2gltf): nlohmann::json::dump() throws
// type_error 316 on invalid UTF-8, which would end the program. Names are arbitrary bytes
// (reader/raw3ds.h).
TEST(FuzzRegressions, DumpJsonLatin1MaterialName) {
  const auto bytes = slurp(fs::path(P3DS_FUZZ_REGRESSIONS_DIR) / "dump_json_latin1_material_name.3ds");
  ASSERT_EQ(bytes.size(), 58u);
  auto d = p3ds::fuzz::dumpPipeline(bytes, "latin1.3ds");
  EXPECT_TRUE(d.ok);
  for (const auto& v : d.violations) ADD_FAILURE() << v;
}

TEST(FuzzRegressions, DumpJsonCutUtf8ObjectAndMapNames) {
  const auto bytes =
      slurp(fs::path(P3DS_FUZZ_REGRESSIONS_DIR) / "dump_json_cut_utf8_object_and_map_names.3ds");
  ASSERT_EQ(bytes.size(), 147u);
  auto d = p3ds::fuzz::dumpPipeline(bytes, "cut_utf8.3ds");
  auto g = p3ds::fuzz::gltfPipeline(bytes, "cut_utf8.3ds");
  EXPECT_TRUE(d.ok);
  for (const auto& v : d.violations) ADD_FAILURE() << v;
  for (const auto& v : g.violations) ADD_FAILURE() << v;
}

}  // namespace

#include "scene/scene_json.h"

namespace {

// A number too large for a double ("1e9990") makes nlohmann::json::parse throw out_of_range (406),
// not parse_error; `phong3ds render scene.json` must report a clear error naming the file, not
// end by std::terminate.
TEST(FuzzRegressions, SceneJsonNumberOverflow1e9990) {
  const auto bytes = slurp(fs::path(P3DS_FUZZ_REGRESSIONS_DIR) / "scene_json_number_overflow_1e9990.json");
  const std::string text(bytes.begin(), bytes.end());
  p3ds::Scene scene;
  p3ds::Diagnostics diag("overflow.json");
  bool ok = true;
  EXPECT_NO_THROW(ok = p3ds::sceneFromJsonText(text, fs::temp_directory_path(), scene, diag));
  EXPECT_FALSE(ok);
  EXPECT_TRUE(diag.hasErrors());
}

// Every committed scene regression: parses, or is rejected with errors, each one line; never throws.
TEST(FuzzRegressions, EveryCommittedSceneJsonCrasherIsRejectedCleanly) {
  const auto files = regressionFiles(".json");
  ASSERT_GE(files.size(), 1u) << "the .json regressions of " << P3DS_FUZZ_REGRESSIONS_DIR << " are missing";
  for (const auto& p : files) {
    const auto bytes = slurp(p);
    ASSERT_FALSE(bytes.empty()) << p;
    p3ds::Scene scene;
    p3ds::Diagnostics diag(p.filename().string());
    bool ok = true;
    EXPECT_NO_THROW(ok = p3ds::sceneFromJsonText(std::string(bytes.begin(), bytes.end()),
                                                 fs::temp_directory_path(), scene, diag))
        << p.filename();
    if (!ok) {
      EXPECT_TRUE(diag.hasErrors()) << p.filename() << ": rejected without an error";
    }
    for (const auto& d : diag.items()) EXPECT_EQ(d.str().find('\n'), std::string::npos) << d.str();
  }
}

}  // namespace
