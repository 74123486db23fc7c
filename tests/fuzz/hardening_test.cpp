// Paths, outputs and limits against hostile input, through the real programs (3ds2gltf,
// phong3ds render); the library contract of core/paths.h is tested in tests/core/paths_test.cpp.
// Each test builds its own files in a fresh temporary folder:
//   <tmp>/outside/secret*.png     files that must never be read or copied
//   <tmp>/model/model.3ds         the input, whose map names try to reach them
//   <tmp>/model/ok.png            the one texture that may be used (the control)
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/atomic_file.h"
#include "proc.h"
#include "reader/raw3ds.h"
#include "writer3ds/writer3ds.h"

namespace {
namespace fs = std::filesystem;
using p3ds::fuzz::runProcess;
using p3ds::fuzz::slurpText;

// PNG signature + a marker: enough for the glTF writer's PNG sniffing, and findable in any
// output that copied or embedded the bytes.
std::string pngWithMarker(const std::string& marker) {
  return std::string("\x89PNG\r\n\x1a\n", 8) + marker + std::string(64, '\0');
}

void writeFile(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << bytes;
}
void writeFile(const fs::path& p, const std::vector<uint8_t>& bytes) {
  writeFile(p, std::string(bytes.begin(), bytes.end()));
}

struct TempDir {
  fs::path root;
  explicit TempDir(const std::string& name) {
    root = fs::temp_directory_path() / ("p3ds_hardening_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

// Every file below dir whose bytes contain `marker`.
std::vector<fs::path> filesContaining(const fs::path& dir, const std::string& marker) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && slurpText(e.path()).find(marker) != std::string::npos) out.push_back(e.path());
  return out;
}

// A one-triangle mesh using material `mat`, and materials whose diffuse maps have the given names.
std::vector<uint8_t> modelWithMaps(const std::vector<std::string>& map_names) {
  p3ds::raw::File f;
  f.root_id = 0x4D4D;
  f.m3d_version = 3;
  for (size_t i = 0; i < map_names.size(); ++i) {
    p3ds::raw::Material m;
    std::string name = "m";  // appended: GCC 12 warns falsely (-Wrestrict) on "m" + std::string
    name += std::to_string(i);
    m.name = name;
    p3ds::raw::MapBlock b;
    b.chunk_id = 0xA200;
    b.amount = p3ds::raw::Percent{p3ds::raw::Percent::Kind::Int, 100, 0.0f};
    b.file = map_names[i];
    m.maps[static_cast<size_t>(p3ds::raw::MapSlot::Texture1)] = b;
    f.materials.push_back(m);
  }
  p3ds::raw::Object o;
  o.name = "tri";
  o.mesh = p3ds::raw::Mesh{};
  o.mesh->points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  o.mesh->uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  for (uint16_t i = 0; i < map_names.size(); ++i) {
    o.mesh->faces.push_back({0, 1, 2, 7});
    std::string group = "m";
    group += std::to_string(i);
    o.mesh->groups.push_back({group, {i}});
  }
  f.objects.push_back(o);
  return p3ds::w3ds::write3ds(f);
}

const std::string kGltf = P3DS_3DS2GLTF_EXE;

p3ds::fuzz::RunResult run(const std::vector<std::string>& argv, const fs::path& dir, double timeout = 60) {
  return runProcess(argv, dir / "stdout.txt", dir / "stderr.txt", timeout);
}

// ---- 3ds2gltf: textures --------------------------------------------------------------------

void checkNothingOutsideIsCopied(bool glb) {
  TempDir t(glb ? "copy_glb" : "copy_gltf");
  const fs::path model = t.root / "model", out = t.root / "out";
  writeFile(t.root / "outside" / "secret.png", pngWithMarker("SECRET-OUTSIDE"));
  writeFile(t.root / "secret.png", pngWithMarker("SECRET-PARENT"));
  writeFile(model / "ok.png", pngWithMarker("OK-MARKER"));
  fs::create_symlink(t.root / "secret.png", model / "link.png");
  const std::vector<std::string> names = {"ok.png",
                                          "../secret.png",
                                          "..\\secret.png",
                                          "../outside/secret.png",
                                          "..\\OUTSIDE\\SECRET.PNG",
                                          (t.root / "outside" / "secret.png").string(),
                                          "C:..\\secret.png",
                                          "C:\\secret.png",
                                          "link.png",
                                          "sub/../../secret.png",
                                          "\\\\host\\share\\secret.png"};
  writeFile(model / "model.3ds", modelWithMaps(names));
  fs::create_directories(out);
  const fs::path dest = out / (glb ? "model.glb" : "model.gltf");
  auto r = run({kGltf, (model / "model.3ds").string(), "-o", dest.string()}, t.root);
  ASSERT_EQ(r.exit_code, 0) << r.describe() << "\n" << slurpText(t.root / "stderr.txt");
  ASSERT_TRUE(fs::exists(dest));
  // Control: the allowed texture did make it into the output.
  EXPECT_FALSE(filesContaining(out, "OK-MARKER").empty())
      << "ok.png was not copied/embedded: the check below would prove nothing";
  for (const auto& p : filesContaining(out, "SECRET-"))
    ADD_FAILURE() << "a file from outside the model folder reached " << p;
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), glb ? 1 : 3)
      << "expected only model.gltf + model.bin + ok.png (or model.glb)";
  if (!glb) {
    auto j = nlohmann::json::parse(slurpText(dest));
    for (const auto& img : j.value("images", nlohmann::json::array())) {
      const std::string uri = img.value("uri", "");
      EXPECT_EQ(uri.find(".."), std::string::npos) << uri;
      EXPECT_NE(uri.rfind('/', 0), 0u) << uri;
    }
  }
}

TEST(HostilePaths, Gltf_TextureNamesPointingOutsideAreNeverCopied) { checkNothingOutsideIsCopied(false); }
TEST(HostilePaths, Glb_TextureNamesPointingOutsideAreNeverEmbedded) { checkNothingOutsideIsCopied(true); }

// ---- 3ds2gltf: an output never overwrites an input ------------------------------------------

TEST(HostileOutputs, ConverterRefusesOutputThatIsTheInput) {
  TempDir t("same");
  const auto bytes = modelWithMaps({"ok.png"});
  // The .3ds is named like the output (read3dsFile does not look at extensions).
  writeFile(t.root / "model.gltf", bytes);
  auto r = run({kGltf, (t.root / "model.gltf").string(), "-o", (t.root / "model.gltf").string()}, t.root);
  EXPECT_NE(r.exit_code, 0) << r.describe();
  EXPECT_EQ(slurpText(t.root / "model.gltf"), std::string(bytes.begin(), bytes.end()));
  // Through a symbolic link.
  writeFile(t.root / "in.3ds", bytes);
  fs::create_symlink(t.root / "in.3ds", t.root / "link.glb");
  r = run({kGltf, (t.root / "in.3ds").string(), "-o", (t.root / "link.glb").string()}, t.root);
  EXPECT_NE(r.exit_code, 0) << r.describe();
  EXPECT_EQ(slurpText(t.root / "in.3ds"), std::string(bytes.begin(), bytes.end()));
}

TEST(HostileOutputs, ConverterNeverOverwritesAnInputThroughItsBinSidecar) {
  TempDir t("sidecar");
  const auto bytes = modelWithMaps({"ok.png"});
  writeFile(t.root / "scene.bin", bytes);  // the input is named like the .bin the .gltf gets
  auto r = run({kGltf, (t.root / "scene.bin").string(), "-o", (t.root / "scene.gltf").string()}, t.root);
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 4) << r.describe();
  EXPECT_EQ(slurpText(t.root / "scene.bin"), std::string(bytes.begin(), bytes.end()))
      << "the input was overwritten by the .bin";
}

TEST(HostileOutputs, ConverterWritingIntoTheModelFolderLeavesItsTextureIntact) {
  TempDir t("inplace");
  const std::string ok = pngWithMarker("OK-MARKER");
  writeFile(t.root / "ok.png", ok);
  writeFile(t.root / "model.3ds", modelWithMaps({"ok.png", "OK.PNG"}));
  auto r = run({kGltf, (t.root / "model.3ds").string(), "-o", (t.root / "model.gltf").string()}, t.root);
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_EQ(slurpText(t.root / "ok.png"), ok);
}

// ---- whole or nothing ------------------------------------------------------------------------

TEST(HostileOutputs, FailedConversionLeavesTheOldOutputAndNoTemporary) {
  TempDir t("failed");
  writeFile(t.root / "bad.3ds", std::string("not a 3ds file at all"));
  writeFile(t.root / "out" / "model.gltf", std::string("OLD CONTENT"));
  auto r =
      run({kGltf, (t.root / "bad.3ds").string(), "-o", (t.root / "out" / "model.gltf").string()}, t.root);
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_EQ(slurpText(t.root / "out" / "model.gltf"), "OLD CONTENT");
  EXPECT_EQ(std::distance(fs::directory_iterator(t.root / "out"), fs::directory_iterator()), 1)
      << "a temporary or .bin was left";
}

// A big mesh so that the conversion takes long enough to be interrupted part way.
std::vector<uint8_t> bigModel() {
  p3ds::raw::File f;
  f.root_id = 0x4D4D;
  p3ds::raw::Material m;
  m.name = "m";
  f.materials.push_back(m);
  for (int obj = 0; obj < 6; ++obj) {
    p3ds::raw::Object o;
    o.name = "grid" + std::to_string(obj);
    o.mesh = p3ds::raw::Mesh{};
    const int n = 180;  // 180 × 180 points, 2 × 179² faces per object
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        o.mesh->points.push_back(
            {static_cast<float>(x), static_cast<float>(y), static_cast<float>((x * y + obj) % 7)});
    for (int y = 0; y + 1 < n; ++y)
      for (int x = 0; x + 1 < n; ++x) {
        auto i = static_cast<uint16_t>(y * n + x);
        o.mesh->faces.push_back({i, static_cast<uint16_t>(i + 1), static_cast<uint16_t>(i + n), 7});
        o.mesh->faces.push_back({static_cast<uint16_t>(i + 1), static_cast<uint16_t>(i + n + 1),
                                 static_cast<uint16_t>(i + n), 7});
      }
    o.mesh->smoothing.assign(o.mesh->faces.size(), 1u);
    f.objects.push_back(o);
  }
  return p3ds::w3ds::write3ds(f);
}

TEST(HostileOutputs, InterruptedConversionLeavesTheOldOutputOrTheWholeNewOne) {
  TempDir t("interrupt");
  writeFile(t.root / "big.3ds", bigModel());
  const fs::path out = t.root / "out" / "big.gltf";
  fs::create_directories(out.parent_path());
  // How long a full run takes (the faster of two: the first may pay for a cold cache), to spread
  // the interruptions over it.
  auto full = run({kGltf, (t.root / "big.3ds").string(), "-o", out.string()}, t.root);
  ASSERT_EQ(full.exit_code, 0) << full.describe();
  const auto again = run({kGltf, (t.root / "big.3ds").string(), "-o", out.string()}, t.root);
  ASSERT_EQ(again.exit_code, 0) << again.describe();
  const double seconds = std::min(full.seconds, again.seconds);
  const std::string complete = slurpText(out);
  ASSERT_TRUE(nlohmann::json::accept(complete));
  // SIGTERM at 1/9 … 8/9 of a full run; if the machine happened to run them all faster than
  // that, at half the last time, and so on, until one is interrupted (at most 16 runs).
  std::vector<double> fractions;
  for (int k = 1; k <= 8; ++k) fractions.push_back(k / 9.0);
  size_t interrupted = 0, leftovers = 0, runs = 0;
  for (size_t i = 0; i < fractions.size() && runs < 16; ++i) {
    writeFile(out, std::string("OLD"));
    const double at = seconds * fractions[i];
    auto r = runProcess({kGltf, (t.root / "big.3ds").string(), "-o", out.string()}, t.root / "stdout.txt",
                        t.root / "stderr.txt", 60, at);
    ++runs;
    const std::string now = slurpText(out);
    EXPECT_TRUE(now == "OLD" || now == complete)
        << "after SIGTERM at " << at << " s: " << now.size() << " bytes, neither old nor whole";
    if (r.signal == SIGTERM) {
      // A signal that lands after the commit (the rename) but before the exit leaves the whole new
      // output, which is allowed; only a run stopped before its commit counts as interrupted.
      if (now == "OLD") ++interrupted;
    } else {
      EXPECT_EQ(r.exit_code, 0) << r.describe();
      EXPECT_EQ(now, complete);
    }
    for (const auto& e : fs::directory_iterator(out.parent_path()))
      if (e.path().filename().string().find(".tmp-") != std::string::npos) {
        ++leftovers;
        fs::remove(e.path());
      }
    if (i + 1 == fractions.size() && interrupted == 0)
      fractions.push_back(std::max(fractions.back() / 2, 0.005));
  }
  std::printf(
      "[hardening] full conversion %.3f s; %zu of %zu runs interrupted by SIGTERM; %zu temporary file(s) "
      "left\n",
      seconds, interrupted, runs, leftovers);
  EXPECT_GE(interrupted, 1u) << "no run was interrupted: the test checked nothing";
  EXPECT_EQ(leftovers, 0u) << "an interrupted run left its temporary file behind";
}

// The mechanism behind the test above, deterministically: a process killed by SIGTERM (or
// SIGINT) while an AtomicFile is open dies of that signal and leaves neither the output nor
// its temporary; a committed file survives.
void killedWhileWriting(int sig) {
  TempDir t("signal" + std::to_string(sig));
  const fs::path kept = t.root / "kept.txt", cut = t.root / "cut.txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (!p3ds::writeFileAtomic(kept, std::string("whole")).empty()) _exit(3);
    p3ds::AtomicFile f(cut);
    if (!f.ok() || !f.write(std::string("half of it"))) _exit(4);
    raise(sig);
    _exit(5);  // not reached: the default action of sig ends the process
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << WEXITSTATUS(status);
  EXPECT_EQ(WTERMSIG(status), sig);
  EXPECT_EQ(slurpText(kept), "whole");
  EXPECT_FALSE(fs::exists(cut));
  for (const auto& e : fs::directory_iterator(t.root))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}
TEST(HostileOutputs, SigtermWhileWritingLeavesNoTemporary) { killedWhileWriting(SIGTERM); }
TEST(HostileOutputs, SigintWhileWritingLeavesNoTemporary) { killedWhileWriting(SIGINT); }

// ---- phong3ds render: outputs and limits -----------------------------------------------------

const std::string kPhong = P3DS_PHONG3DS_EXE;

std::string tinyScene(const std::string& image_extra = "", const std::string& map_file = "") {
  std::string maps =
      map_file.empty() ? "" : R"(, "maps": {"diffuse": {"file": ")" + map_file + R"(", "amount": 1.0}})";
  return R"({"camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 35},
  "image": {"width": 8, "height": 8, "spp": 1)" +
         image_extra + R"(},
  "lights": [{"type": "point", "position": [-3, 3, 3], "color": [1, 1, 1]}],
  "materials": {"green": {"diffuse": [0.1, 0.55, 0.1])" +
         maps + R"(}},
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "green"}]})";
}

TEST(HostileOutputs, RenderRefusesToWriteOverItsSceneFile) {
  TempDir t("render_scene");
  const std::string scene = tinyScene();
  writeFile(t.root / "scene.json", scene);
  fs::create_symlink(t.root / "scene.json", t.root / "out.png");
  auto r =
      run({kPhong, "render", (t.root / "scene.json").string(), "-o", (t.root / "out.png").string(), "-q"},
          t.root);
  EXPECT_NE(r.exit_code, 0) << r.describe();
  EXPECT_EQ(slurpText(t.root / "scene.json"), scene);
}

TEST(HostileOutputs, RenderRefusesToWriteOverATextureItReads) {
  TempDir t("render_texture");
  // A real 2x2 grey PNG texture (71 bytes: signature, IHDR, IDAT, IEND).
  const unsigned char png[] = {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00, 0x00, 0x00, 0x0D,
                               0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02,
                               0x08, 0x00, 0x00, 0x00, 0x00, 0x57, 0xDD, 0x52, 0xF8, 0x00, 0x00, 0x00,
                               0x0E, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9C, 0x63, 0x68, 0x68, 0x60, 0x68,
                               0x68, 0x00, 0x00, 0x06, 0x06, 0x02, 0x01, 0x2C, 0xC1, 0x50, 0xD7, 0x00,
                               0x00, 0x00, 0x00, 0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};
  const std::string tex(reinterpret_cast<const char*>(png), sizeof png);
  writeFile(t.root / "tex.png", tex);
  writeFile(t.root / "scene.json", tinyScene("", "tex.png"));
  auto r =
      run({kPhong, "render", (t.root / "scene.json").string(), "-o", (t.root / "tex.png").string(), "-q"},
          t.root);
  EXPECT_NE(r.exit_code, 0) << r.describe() << ": the render replaced the texture it was reading";
  EXPECT_EQ(slurpText(t.root / "tex.png"), tex);
}

TEST(HostileLimits, SceneImageSizeAndSamplesAreBoundedWithAClearError) {
  TempDir t("limits_scene");
  struct Case {
    std::string extra, key;
  } cases[] = {{R"(, "width": 100000)", "width"},
               {R"(, "height": 16385)", "height"},
               {R"(, "width": 16384, "height": 16384)", "image"},
               {R"(, "spp": 100000)", "spp"},
               {R"(, "spp": 0)", "spp"},
               {R"(, "width": -5)", "width"},
               {R"(, "width": 1e300)", "width"}};
  for (const auto& c : cases) {
    writeFile(t.root / "scene.json", tinyScene(c.extra));
    auto r = run({kPhong, "render", (t.root / "scene.json").string(), "-o", (t.root / "out.png").string()},
                 t.root, 20);
    EXPECT_EQ(r.exit_code, 2) << c.extra << ": " << r.describe();
    std::string first;
    const size_t lines = p3ds::fuzz::countLines(t.root / "stderr.txt", &first);
    EXPECT_GE(lines, 1u) << c.extra;
    EXPECT_LE(lines, 5u) << c.extra;
    EXPECT_NE(first.find(c.key), std::string::npos)
        << c.extra << ": the error should name the key; got: " << first;
    EXPECT_FALSE(fs::exists(t.root / "out.png")) << c.extra;
  }
}

TEST(HostileLimits, FlagImageSizeAndSamplesAreBoundedWithAClearError) {
  TempDir t("limits_flags");
  writeFile(t.root / "scene.json", tinyScene());
  const std::vector<std::vector<std::string>> cases = {{"--size", "100000"}, {"--size", "16384x16384"},
                                                       {"--size", "0"},      {"--spp", "5000"},
                                                       {"--spp", "-1"},      {"--spp", "1e9"}};
  for (const auto& c : cases) {
    std::vector<std::string> argv = {kPhong, "render", (t.root / "scene.json").string(), "-o",
                                     (t.root / "out.png").string()};
    argv.insert(argv.end(), c.begin(), c.end());
    auto r = run(argv, t.root, 20);
    EXPECT_EQ(r.exit_code, 1) << c[0] << " " << c[1] << ": " << r.describe();
    EXPECT_NE(slurpText(t.root / "stderr.txt").find(c[0]), std::string::npos)
        << c[0] << " " << c[1] << ": the error should name the flag";
    EXPECT_FALSE(fs::exists(t.root / "out.png"));
  }
}

}  // namespace
