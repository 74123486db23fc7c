#pragma once
// phong3ds view: one HTML page that shows a model in three.js with 3ds Max's exact Phong/Blinn
// law (a ShaderMaterial evaluating docs/MODEL.md §2 from material.extras.phong) and with
// three's glTF PBR material, plus a Blinn Basic Parameters panel (docs/VIEWER.md).
//
// The page is self-contained: three.js (compiled into the program from npm's `three`), the
// viewer's modules and shaders, and the model as an embedded .glb (or .gltf with data: URIs)
// are inlined, base64-encoded; its loader (assets/loader.js) turns them into blob: URLs behind
// an import map, so nothing is fetched and the file opens from the file system.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/diag.h"
#include "scene/scene.h"

namespace p3ds::viewer {

// The compiled-in asset `name` (a module specifier such as "three" or "p3ds/viewer.js", or
// "phong.frag", "viewer.css"), or nullopt.
std::optional<std::string_view> asset(std::string_view name);

// What a page shows: the model (glTF, binary or JSON with embedded buffers and images) and
// the view: camera, lights, scene ambient, background, image size, terms, analytic spheres
// (docs/VIEWER.md, "view JSON"), all in the model's glTF (Y-up) coordinates.
struct ViewerModel {
  std::string title;          // the input's file name
  std::vector<uint8_t> gltf;  // .glb bytes, or .gltf JSON text with data: URIs
  bool binary = true;         // gltf holds a .glb
  nlohmann::json view = nlohmann::json::object();
};

struct LoadOptions {
  std::vector<std::filesystem::path> texture_paths;  // after the model's own folder
};

// Reads IN.3ds / IN.mli (converted through the glTF writer, with the camera and lights the
// tracer would use: scene/default_view.h fitDefaultView), SCENE.json (spheres and boxes become
// meshes; spheres are also listed so the shader intersects them exactly), or IN.gltf / IN.glb
// (embedded as they are; external buffers and images next to the file become data: URIs).
// On failure returns the exit code (kExitBadInput, kExitUnsupported) with errors in diag.
ExitCode loadModel(const std::filesystem::path& in, const LoadOptions& options, ViewerModel& out,
                   Diagnostics& diag);

// The whole page. With embed_model false the page fetches the model from `model_url`
// (--serve: models too large to inline); three.js and the viewer stay inlined.
std::string viewerPage(const ViewerModel& model, bool embed_model = true,
                       const std::string& model_url = "model.glb");

// The pieces the figures gallery reuses: the <style>, and the <script> blocks that define the
// import map and run `entry_module` (e.g. "p3ds/gallery.js"). `extra_data` is inserted before
// the loader (data blocks the entry module reads).
std::string styleBlock();
std::string moduleBlocks(std::string_view entry_module, const std::string& extra_data = "");

// A live panel for the figures gallery (assets/gallery.js): `scene`'s camera, lights and first
// sphere with its material, rendered with the 3ds Max law, and the material panel whose
// `parameter` slider ("specular_level", "glossiness", "soften") sweeps the figure. The page
// needs liveScripts() once, after every panel.
std::string livePanelHtml(const Scene& scene, const std::string& title, const std::string& parameter);
std::string liveScripts();

// Standard base64 (RFC 4648, with padding).
std::string base64(std::string_view bytes);
// JSON text safe inside <script> (every '<' written as \u003c).
std::string scriptSafeJson(const nlohmann::json& j);

// --serve: a blocking HTTP/1.0 server on 127.0.0.1:port (0: any free port) that answers GET /
// with `page` and GET /model.glb (or model.gltf) with the model, 404 otherwise, 405 for any
// other method; requests are read up to 8 KB with a 10 s timeout, one at a time. Prints the
// URL on stdout and runs until SIGINT/SIGTERM (returns kExitOk) or a socket error
// (kExitWriteFailed, with the reason in error).
ExitCode serve(const std::string& page, const ViewerModel& model, int port, std::string& error);

}  // namespace p3ds::viewer
