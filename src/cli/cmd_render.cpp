// phong3ds render SCENE.json|IN.3ds|IN.gltf|IN.glb -o OUT.png|OUT.exr   (docs/SCENE.md, docs/CLI.md)
//
// A scene JSON file (scene/scene_json.h), a .3ds/.mli file (scene/from3ds.h: its meshes,
// lights and camera) or a glTF 2.0 file (gltf/gltf_reader.h: meshes, PBR or extras.phong
// materials, camera, directional lights); without a camera a three-quarter view fitted to its
// bounds, without lights a key light (scene/default_view.h); rendered by the tracer (tracer/render.h).
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/render_output.h"
#include "core/diag.h"
#include "core/progress.h"
#include "gltf/gltf_reader.h"
#include "reader/reader.h"
#include "scene/default_view.h"
#include "scene/from3ds.h"
#include "scene/instances.h"
#include "scene/scene_json.h"
#include "tracer/render.h"

namespace p3ds::cli {
namespace {

constexpr const char* kHelp =
    "usage: phong3ds render SCENE.json|IN.3ds|IN.gltf|IN.glb -o OUT.png|OUT.exr [options]\n"
    "\n"
    "Ray-traces a scene with the exact 3ds Max Phong law: a scene JSON file (docs/SCENE.md: camera,\n"
    "image, ambient, shadows, terms, lights, materials, objects), or a .3ds/.mli file with its\n"
    "own camera and lights (without a camera: a three-quarter view fitted to its bounds; without\n"
    "lights: a key light), or a glTF 2.0 file with its PBR materials (the glTF 2.0 BRDF, linear\n"
    "shading, sRGB output) or their extras.phong, its camera and directional lights (the same\n"
    "defaults). PNG is 8-bit (clamped), EXR 32-bit float (unclamped).\n"
    "\n"
    "  -o FILE            output image, .png or .exr (written whole or not at all)\n"
    "  --threads N        worker threads (default: every core)\n"
    "  --spp N            samples per pixel, 1-4096 (overrides the scene; .3ds default 16)\n"
    "  --size W[xH]       image size, 1-16384 per side (overrides the scene; .3ds default 512)\n"
    "  --seed N           sample jitter seed (default 981)\n"
    "  --frame N          .3ds: the keyframer frame to render, every mesh instance placed by its\n"
    "                     node (default: the first frame of the file's segment)\n"
    "  --brdf phong|gltf  glTF input: the law of a material that carries both extras.phong and PBR\n"
    "                     (default phong; a material without extras.phong always takes gltf)\n"
    "  --no-shadows       no shadow rays\n"
    "  --shading pixel|vertex\n"
    "                     where meshes are lit (overrides the scene's \"shading\"; default pixel):\n"
    "                     at every hit, or at the vertices with the colour interpolated across\n"
    "                     each triangle (Gouraud, as fixed-function OpenGL); spheres and boxes\n"
    "                     are always lit per pixel\n"
    "  --force-two-sided  draw both sides of every surface (3ds Max's \"Force 2-Sided\"); by\n"
    "                     default a surface whose material is not 2-sided is seen from its\n"
    "                     front only, as 3ds Max renders it (flipped or open meshes show holes)\n"
    "  --terms-out PREFIX also write PREFIX_ambient, PREFIX_diffuse and PREFIX_specular images\n"
    "                     (same format as -o; 0 where no surface is hit)\n"
    "  --texture-path DIR another folder where texture maps may be found (repeatable; the\n"
    "                     scene's own folder is always searched first)\n"
    "  -v                 one line of statistics on stderr\n"
    "  -q                 nothing on stderr but a fatal error\n"
    "  --help             this text\n"
    "\n"
    "exit codes: 0 ok, 1 usage error, 2 unreadable or invalid input, 4 output not written\n";

int run(const std::vector<std::string>& args) {
  std::string input, output, terms_prefix;
  int threads = 0, spp = 0, width = 0, height = 0;
  std::optional<int> frame;
  long long seed = static_cast<long long>(kDefaultSeed);
  bool verbose = false, quiet = false, no_shadows = false, force_two_sided = false;
  std::vector<std::filesystem::path> texture_dirs;
  std::optional<GltfLaw> law;
  std::optional<Shading> shading;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) { return nextArg(args, i, out); };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (a == "-o" || a == "--output") {
      if (!value(output)) return usageError("phong3ds render", "-o needs a file name");
    } else if (a == "--threads") {
      if (!value(v) || !parseInt(v, 1, 256, threads))
        return usageError("phong3ds render", "--threads needs an integer 1-256");
    } else if (a == "--spp") {
      if (!value(v) || !parseInt(v, 1, kMaxSpp, spp))
        return usageError("phong3ds render", "--spp needs an integer 1-4096");
    } else if (a == "--size") {
      if (!value(v)) return usageError("phong3ds render", "--size needs W or WxH");
      const auto x = v.find('x');
      const std::string w = v.substr(0, x), h = x == std::string::npos ? w : v.substr(x + 1);
      if (!parseInt(w, 1, kMaxImageSide, width) || !parseInt(h, 1, kMaxImageSide, height) ||
          static_cast<long long>(width) * height > kMaxImagePixels)
        return usageError("phong3ds render", "--size needs W or WxH, each 1-16384, at most 2^26 pixels");
    } else if (a == "--seed") {
      int s32 = 0;
      if (!value(v) || !parseInt(v, 0, 2147483647, s32))
        return usageError("phong3ds render", "--seed needs an integer >= 0");
      seed = s32;
    } else if (a == "--frame") {
      int f = 0;
      if (!value(v) || !parseInt(v, -2147483647, 2147483647, f))
        return usageError("render", "--frame needs an integer");
      frame = f;
    } else if (a == "--brdf") {
      if (!value(v) || (v != "phong" && v != "gltf"))
        return usageError("phong3ds render", "--brdf needs phong or gltf");
      law = v == "gltf" ? GltfLaw::Gltf : GltfLaw::Phong;
    } else if (a == "--shading") {
      if (!value(v) || (v != "pixel" && v != "vertex"))
        return usageError("phong3ds render", "--shading needs pixel or vertex");
      shading = v == "vertex" ? Shading::Vertex : Shading::Pixel;
    } else if (a == "--no-shadows") {
      no_shadows = true;
    } else if (a == "--force-two-sided") {
      force_two_sided = true;
    } else if (a == "--terms-out") {
      if (!value(terms_prefix) || terms_prefix.empty())
        return usageError("phong3ds render", "--terms-out needs a prefix");
    } else if (a == "--texture-path") {
      if (!value(v)) return usageError("phong3ds render", "--texture-path needs a folder");
      texture_dirs.emplace_back(v);
    } else if (a == "-v" || a == "--verbose") {
      verbose = true;
    } else if (a == "-q" || a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("phong3ds render", "unknown option '" + a + "'");
    } else if (input.empty()) {
      input = a;
    } else {
      return usageError("phong3ds render", "more than one input ('" + input + "', '" + a + "')");
    }
  }
  if (input.empty()) return usageError("phong3ds render", "no input scene (.json or .3ds)");
  if (output.empty()) return usageError("phong3ds render", "no output file (-o OUT.png|OUT.exr)");
  if (imageFormatFor(output) == ImageFormat::Unknown)
    return usageError("phong3ds render", "output '" + output + "' must end in .png or .exr");

  Scene scene;
  Diagnostics diag(input);
  std::string ext = std::filesystem::path(input).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::vector<std::filesystem::path> inputs{input};
  if (ext == ".json" && frame)
    return usageError("render", "--frame needs a .3ds input (a scene JSON file has no keyframer)");
  const bool is_gltf = ext == ".gltf" || ext == ".glb";
  if (law && !is_gltf) return usageError("phong3ds render", "--brdf needs a .gltf or .glb input");
  if (is_gltf && frame) return usageError("phong3ds render", "--frame needs a .3ds input");
  if (is_gltf) {
    if (!readGltfScene(input, law.value_or(GltfLaw::Phong), scene, diag)) {
      printDiagnostics("render", diag, false);
      return kExitBadInput;
    }
    fitDefaultView(scene);
    if (scene.meshes.empty()) diag.warn("", "no meshes: the image shows only the background");
  } else if (ext == ".json") {
    if (!readSceneJson(input, scene, diag)) {
      printDiagnostics("render", diag, quiet);
      return kExitBadInput;
    }
  } else {
    ReadResult rr = read3dsFile(input);
    if (!rr.ok) {
      diag.append(rr.diagnostics);
      printDiagnostics("render", diag, false);
      if (!diag.hasErrors())
        std::fprintf(stderr, "phong3ds render: %s: not a .3ds/.mli file\n", input.c_str());
      return kExitBadInput;
    }
    diag.append(rr.diagnostics);
    From3dsResult fr = sceneFrom3ds(rr.file, diag);
    std::filesystem::path dir = std::filesystem::path(input).parent_path();
    // The fitted view and key light come from the first frame, so that every frame of an
    // animation is seen from the same place (the file's own camera moves with its nodes).
    Scene first = sceneAtFrame(fr.scene, fr.scene.first_frame);
    first.source_dir = dir.empty() ? "." : dir.string();
    first.image.width = first.image.height = 512;
    first.image.spp = 16;
    fitDefaultView(first);
    if (!frame || *frame == fr.scene.first_frame) {
      scene = std::move(first);
    } else {
      scene = sceneAtFrame(fr.scene, *frame);
      scene.source_dir = first.source_dir;
      scene.image = first.image;
      if (!fr.scene.has_camera) scene.camera = first.camera, scene.has_camera = first.has_camera;
      if (fr.scene.lights.empty()) scene.lights = first.lights, scene.ambient = first.ambient;
    }
    if (scene.meshes.empty()) diag.warn("", "no meshes: the image shows only the background");
  }
  if (spp > 0) scene.image.spp = spp;
  if (width > 0) {
    scene.image.width = width;
    scene.image.height = height;
  }
  if (no_shadows) scene.shadows = false;
  if (shading) scene.shading = *shading;

  RenderOptions opt;
  opt.threads = threads;
  opt.seed = static_cast<uint64_t>(seed);
  opt.terms = !terms_prefix.empty();
  opt.force_two_sided = force_two_sided;
  if (!texture_dirs.empty()) {
    opt.texture_dirs.emplace_back(scene.source_dir);
    for (const auto& d : texture_dirs) opt.texture_dirs.push_back(d);
  }
  Progress progress("render", static_cast<size_t>(scene.image.height), quiet);
  opt.progress = &progress;
  RenderResult result;
  const bool ok = render(scene, opt, result, diag);
  progress.finish();
  printDiagnostics("render", diag, quiet);
  if (!ok) return kExitBadInput;
  // An output never replaces an input: the scene file and every texture the render read.
  inputs.insert(inputs.end(), result.textures_read.begin(), result.textures_read.end());
  const std::string e =
      writeRender(output, result, renderMetadata(scene, opt, result.stats), inputs, terms_prefix);
  if (!e.empty()) {
    std::fprintf(stderr, "phong3ds render: cannot write %s\n", e.c_str());
    return kExitWriteFailed;
  }
  if (verbose && !quiet) {
    const RenderStats& s = result.stats;
    std::fprintf(
        stderr,
        "phong3ds render: %dx%d at %d spp, %zu objects, %zu meshes, %zu lights; %llu primary + %llu shadow "
        "rays, %llu shaded samples, %zu textures; prepare %.1f ms, render %.1f ms on %d threads (%.1f M "
        "primary rays/s)\n",
        scene.image.width, scene.image.height, scene.image.spp, scene.objects.size(), scene.meshes.size(),
        scene.lights.size(), static_cast<unsigned long long>(s.primary_rays),
        static_cast<unsigned long long>(s.shadow_rays), static_cast<unsigned long long>(s.shaded_samples),
        s.textures_loaded, s.prepare_seconds * 1e3, s.seconds * 1e3, s.threads,
        s.seconds > 0 ? static_cast<double>(s.primary_rays) / s.seconds * 1e-6 : 0.0);
  }
  return kExitOk;
}

const Registrar kRender{Command{
    "render", "ray-trace a scene JSON, .3ds or glTF file to PNG/EXR (3ds Max Phong or the glTF BRDF)", run}};

}  // namespace
}  // namespace p3ds::cli
