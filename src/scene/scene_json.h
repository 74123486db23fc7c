#pragma once
// Scene JSON (docs/SCENE.md) → canonical Scene.
//
// Strict: an unknown key, a value of the wrong type or out of range is an error naming the
// key's path ("objects[1].size[2]: expected a number"), reported in `diag`; the result is false
// when any error was found. Keys and their meaning:
//   camera   {eye, target, up: [x,y,z], fov_deg: (0, 180)}                 default CameraDesc
//   image    {width, height: 1…16384 with width·height ≤ 2^26, spp: 1…4096,
//             background: [r,g,b] ≥ 0, checker: bool}                      default ImageDesc
//   ambient  [r,g,b] ≥ 0 (scene ambient light)                             default 0
//   shadows  bool                                                           default true
//   shading  "pixel" | "vertex" (meshes lit per hit, or per vertex: Gouraud)  default "pixel"
//   terms    subset of ["ambient", "diffuse", "specular"] (≥ 1 entry)       default all three
//   lights   [{type: "point"|"directional", position | direction: [x,y,z] (direction non-zero),
//              color: [r,g,b] ≥ 0 (default white), multiplier: number ≥ 0 (default 1)}]
//   materials {name: extras.phong object (schema/phong_json.h; missing keys → 3ds Max defaults)}
//   objects  [{type: "sphere", center, radius > 0, material,
//              tessellation: [rings 2…512, segments 3…1024] (optional: the sphere as a UV-sphere
//              triangle mesh, scene/mesh_shapes.h uvSphereMesh, in place of the analytic one)},
//             {type: "box", center, size > 0, rotation_deg (X then Y then Z), material},
//             {type: "3ds", file, material?, up: "z"|"y" (default "z": the file's Z-up is turned
//              into the scene's Y-up, (x, y, z) → (x, z, −y)), offset: [x,y,z], scale: > 0}]
//   An object without "material" uses a new 3ds Max Standard material (appended once).
//   A "3ds" object's meshes, materials and nothing else (its lights and camera are ignored) are
//   merged in; its file name resolves relative to the scene file's folder and may not leave it.
// Scene::source_dir is set to the scene file's folder (texture names resolve there).
#include <filesystem>
#include <string>

#include "core/diag.h"
#include "scene/scene.h"

namespace p3ds {

// Hard limits (also stated in the CLI's --help).
inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 1LL << 26;
inline constexpr int kMaxSpp = 4096;

// Parses JSON text. `base_dir` is where relative file names ("3ds" objects, maps) resolve.
bool sceneFromJsonText(const std::string& text, const std::filesystem::path& base_dir, Scene& out,
                       Diagnostics& diag);
// Reads the file (at most 64 MiB); diag's file name is the path as given.
bool readSceneJson(const std::filesystem::path& path, Scene& out, Diagnostics& diag);

}  // namespace p3ds
