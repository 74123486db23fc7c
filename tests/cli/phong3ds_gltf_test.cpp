// phong3ds render FILE.gltf|FILE.glb as a user runs it: our conversion renders with --brdf phong
// (the default) as the .3ds does and differently with --brdf gltf; --brdf is refused for other
// inputs and for other values; a bad glTF is one line naming the file, exit 2, and no image.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_files.h"
#include "core/file.h"
#include "gltf/fixtures.h"
#include "image/image.h"
#include "support/test_dir.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;

struct Tmp : test::TestDir {
  Tmp() : TestDir("p3ds_cli_gltf_") {}
};

int runIn(const std::string& exe, const std::string& args, const fs::path& err = "/dev/null") {
  const std::string cmd = exe + " " + args + " >/dev/null 2>" + err.string();
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

double meanAbs(const ImageF& a, const ImageF& b) {
  EXPECT_EQ(a.rgb.size(), b.rgb.size());
  double s = 0.0;
  for (size_t i = 0; i < a.rgb.size() && i < b.rgb.size(); ++i)
    s += std::abs(static_cast<double>(a.rgb[i] - b.rgb[i]));
  return s / static_cast<double>(std::max<size_t>(a.rgb.size(), 1));
}

TEST(CliPhong3dsGltf, RenderGltfWithEitherLaw) {
  Tmp t;
  const fs::path in = t.dir / "phong.3ds";
  fixtures::writeBytes(in, w3ds::write3ds(fixtures::phong()));
  ASSERT_EQ(runIn(P3DS_3DS2GLTF_EXE, "'" + in.string() + "' -o '" + (t.dir / "phong.glb").string() + "'"), 0);
  const std::string common = " --size 64 --spp 4 --threads 1 -q";
  auto render = [&](const std::string& input, const std::string& out, const std::string& extra) {
    return runIn(P3DS_PHONG3DS_EXE, "render '" + (t.dir / input).string() + "' -o '" +
                                        (t.dir / out).string() + "'" + common + extra);
  };
  ASSERT_EQ(render("phong.3ds", "ref.png", ""), 0);
  ASSERT_EQ(render("phong.glb", "default.png", ""), 0);
  ASSERT_EQ(render("phong.glb", "phong.png", " --brdf phong"), 0);
  ASSERT_EQ(render("phong.glb", "gltf.png", " --brdf gltf"), 0);
  const ImageF ref = test::pngFile(t.dir / "ref.png"), def = test::pngFile(t.dir / "default.png"),
               ph = test::pngFile(t.dir / "phong.png"), gl = test::pngFile(t.dir / "gltf.png");
  EXPECT_EQ(def.rgb, ph.rgb);              // phong is the default
  EXPECT_LT(meanAbs(ref, ph), 1.0 / 255);  // the .3ds's law and view, from the Y-up glTF
  // The PBR factors shade differently (the object covers about a fifth of the image).
  EXPECT_GT(meanAbs(ph, gl), 1.0 / 255);
  EXPECT_GT(meanAbs(ph, gl), 10.0 * meanAbs(ref, ph));
  // --brdf only for glTF input, and only phong or gltf.
  EXPECT_EQ(render("phong.3ds", "x.png", " --brdf gltf"), 1);
  EXPECT_EQ(render("phong.glb", "x.png", " --brdf ggx"), 1);
  EXPECT_FALSE(fs::exists(t.dir / "x.png"));
}

TEST(CliPhong3dsGltf, BadGltfIsOneLineExit2) {
  Tmp t;
  for (const char* name : {"trunc.gltf", "trunc.glb"}) {
    const fs::path f = t.dir / name, err = t.dir / "err.txt", out = t.dir / "o.png";
    std::ofstream(f) << (std::string(name).ends_with(".glb") ? std::string("glTF\x02\0\0\0", 8)
                                                             : std::string("{\"asset\":"));
    EXPECT_EQ(runIn(P3DS_PHONG3DS_EXE, "render '" + f.string() + "' -o '" + out.string() + "'", err), 2)
        << name;
    std::vector<uint8_t> bytes;
    std::string read_error;
    ASSERT_TRUE(readFile(err, bytes, read_error)) << read_error;
    const std::string text(bytes.begin(), bytes.end());
    EXPECT_NE(text.find(f.string()), std::string::npos) << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
}  // namespace p3ds
