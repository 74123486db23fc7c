// phong3ds view IN.3ds|IN.gltf|IN.glb|SCENE.json -o OUT.html | --serve [--port N]
//
// One self-contained HTML page (viewer/viewer.h, docs/VIEWER.md): three.js with 3ds Max's
// exact law as a ShaderMaterial and glTF PBR beside it, the model embedded as a .glb.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/command.h"
#include "core/atomic_file.h"
#include "core/diag.h"
#include "viewer/viewer.h"

namespace p3ds::cli {
namespace {

constexpr const char* kHelp =
    "usage: phong3ds view IN.3ds|IN.gltf|IN.glb|SCENE.json -o OUT.html [options]\n"
    "       phong3ds view IN --serve [--port N]\n"
    "\n"
    "Writes one self-contained HTML page (three.js and the model inlined; nothing is fetched,\n"
    "it opens from the file system) showing the model with 3ds Max's exact Phong/Blinn law and\n"
    "with glTF PBR, toggled or side by side, and a material panel like 3ds Max's Blinn Basic\n"
    "Parameters. The file's camera and lights when it has them, else the default view and key\n"
    "light of 'phong3ds render'. See docs/VIEWER.md.\n"
    "\n"
    "  -o FILE            output page (.html); an existing FILE is kept unless --force\n"
    "  --force            replace an existing output file\n"
    "  --serve            serve the page on http://127.0.0.1 instead (prints the URL; the model\n"
    "                     is fetched by the page, for models too large to inline); Ctrl-C stops\n"
    "  --port N           port for --serve, 0-65535 (default 0: any free port)\n"
    "  --texture-path DIR another folder where texture maps may be found (repeatable)\n"
    "  -v                 one line of statistics on stderr\n"
    "  -q                 nothing on stderr but a fatal error\n"
    "  --help             this text\n"
    "\n"
    "exit codes: 0 ok, 1 usage error, 2 unreadable or invalid input, 3 unsupported input,\n"
    "4 output not written (or exists without --force)\n";

int run(const std::vector<std::string>& args) {
  std::string input, output;
  bool serve = false, force = false, verbose = false, quiet = false, port_given = false;
  int port = 0;
  viewer::LoadOptions lo;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (a == "-o" || a == "--output") {
      if (!nextArg(args, i, output) || output.empty()) return usageError("view", "-o needs a file name");
    } else if (a == "--serve") {
      serve = true;
    } else if (a == "--port") {
      if (!nextArg(args, i, v) || !parseInt(v, 0, 65535, port))
        return usageError("view", "--port needs an integer 0-65535");
      port_given = true;
    } else if (a == "--force") {
      force = true;
    } else if (a == "--texture-path") {
      if (!nextArg(args, i, v)) return usageError("view", "--texture-path needs a folder");
      lo.texture_paths.emplace_back(v);
    } else if (a == "-v" || a == "--verbose") {
      verbose = true;
    } else if (a == "-q" || a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usageError("view", "unknown option '" + a + "'");
    } else if (input.empty()) {
      input = a;
    } else {
      return usageError("view", "more than one input ('" + input + "', '" + a + "')");
    }
  }
  if (input.empty()) return usageError("view", "no input (.3ds, .gltf, .glb or scene .json)");
  if (serve == !output.empty()) return usageError("view", "give either -o OUT.html or --serve");
  if (port_given && !serve) return usageError("view", "--port goes with --serve");
  if (!output.empty()) {
    std::error_code ec;
    if (!force && std::filesystem::exists(output, ec)) {
      std::fprintf(stderr, "phong3ds view: %s: exists (use --force to replace it)\n", output.c_str());
      return kExitWriteFailed;
    }
  }

  Diagnostics diag(input);
  viewer::ViewerModel model;
  const ExitCode code = viewer::loadModel(input, lo, model, diag);
  printDiagnostics("view", diag, quiet);
  if (code != kExitOk) return code;
  const std::string page = viewer::viewerPage(model, !serve, model.binary ? "model.glb" : "model.gltf");
  if (verbose && !quiet)
    std::fprintf(stderr, "phong3ds view: model %zu bytes (%s), page %zu bytes\n", model.gltf.size(),
                 model.binary ? "glb" : "gltf", page.size());
  if (serve) {
    std::string err;
    const ExitCode sc = viewer::serve(page, model, port, err);
    if (sc != kExitOk) std::fprintf(stderr, "phong3ds view: cannot serve: %s\n", err.c_str());
    return sc;
  }
  const std::string e = writeFileAtomic(output, page, {std::filesystem::path(input)});
  if (!e.empty()) {
    std::fprintf(stderr, "phong3ds view: cannot write %s\n", e.c_str());
    return kExitWriteFailed;
  }
  return kExitOk;
}

const Registrar kView{
    Command{"view", "an HTML page: the model in three.js with 3ds Max's exact law and glTF PBR", run}};

}  // namespace
}  // namespace p3ds::cli
