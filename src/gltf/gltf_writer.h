#pragma once
// Canonical Scene → glTF 2.0 (.gltf + .bin + images, or a self-contained .glb), and the way back
// for the exact Phong material (extras.phong). docs/GLTF.md gives every formula and its reason.
//
// Contract:
//  - Output is whole or absent: every file (images, .bin, .gltf/.glb) is first written to a
//    temporary next to its destination, and only when all are written are they renamed into
//    place, the .gltf/.glb last. An output that is the same file as an input is refused.
//  - Geometry: Z-up scenes (Scene::up_axis) become Y-up by (x, y, z) → (x, z, −y) (a rotation,
//    handedness kept; gltf/axes.h); V is flipped (v' = 1 − v). Positions stay in file units.
//    Without keyframer nodes each TriMesh is one root node + one mesh with its points as stored;
//    with them, one glTF node per Scene::nodes entry in its hierarchy, posed at the first frame,
//    each mesh node drawing its TriMesh in object space (T(−pivot) · MESH_MATRIX⁻¹ applied; one
//    glTF mesh per TriMesh and pivot, shared by instances), the camera on a lens node under its
//    keyframer node, and one animation "keyframer" (gltf/animation.cpp; docs/GLTF.md §7). One
//    primitive per TriMesh::Primitive. Accessors carry min/max; every
//    normal is unit length; nothing non-finite is written (a non-finite value is an assertion
//    failure upstream: from3ds never produces one).
//  - Materials: every Scene::materials entry, in order, used or not; PBR approximation (fitted or
//    the formulas, options.pbr) +
//    KHR_materials_specular + KHR_texture_transform; material.extras.phong = materialToJson()
//    (docs/GLTF.md §3) with "source_3ds" = the matching entry of `source_3ds` when it is an object.
//    One warning per lossy step and material.
//  - Textures: TextureMap::file is resolved with core/paths.h findTexture (the model's folder
//    options.texture_folders[0], its subfolders and sibling texture folders, options.texture_tree,
//    then the other texture_folders). PNG and JPEG are carried as they are; any other image is
//    converted to PNG by the p3ds-texconv helper (image/texconv.h; one spawn per file, only when
//    such an image is used). Not found, refused or not convertible → a warning and no texture for
//    that channel; never a dangling URI. .gltf: the image is copied next to the output (name
//    kept, a converted one as NAME.png; a clash between two different images gets "_2",
//    "_3"...); .glb: embedded.
//  - UV transforms: gltf/uv_transform.h khrTextureTransform (3ds Max's convention, V flip and
//    the (0.5, 0.5) pivot folded in). When it has no KHR_texture_transform form (non-uniform tiling
//    with a rotation that is not a multiple of 90°), the transform is baked into an extra
//    TEXCOORD_n set of each primitive using the material, and the texture refers to it.
#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/diag.h"
#include "model/material.h"
#include "scene/scene.h"

namespace p3ds {

// How the PBR factors are chosen (docs/GLTF.md §2): Fitted interpolates the table that
// minimises the perceptual difference between the Phong swatch and the glTF BRDF's
// (gltf/pbr_fit.h); Formulas are the closed-form equivalences alone (3ds2gltf --pbr formulas).
enum class PbrMode { Fitted, Formulas };

struct GltfOptions {
  bool binary = false;                                 // .glb; else .gltf + .bin
  std::vector<std::filesystem::path> texture_folders;  // model folder first, then --texture-path
  std::filesystem::path texture_tree;                  // tree mode: the input tree (core/paths.h step d)
  std::vector<std::filesystem::path> inputs;           // never overwritten
  bool pretty = true;                                  // indent the .gltf JSON
  double fps = 30.0;                                   // frames per second of the keyframer's animation
  PbrMode pbr = PbrMode::Fitted;                       // --pbr: the PBR factors' rule
};

struct GltfStats {
  size_t materials = 0, meshes = 0, primitives = 0, triangles = 0, vertices = 0, images = 0;
  size_t textures_missing = 0;              // texture uses left out (one warning each)
  size_t textures_found = 0;                // distinct texture names carried as images
  std::map<std::string, size_t> converted;  // source format ("TGA") → images converted to PNG
  std::vector<std::string> missing_names;   // distinct names left out, in order of first use
  uint64_t bytes = 0;                       // total bytes written
  size_t animation_channels = 0;            // channels of the keyframer's animation (0: none)
};

struct GltfWriteResult {
  bool ok = false;
  ExitCode code = kExitOk;  // kExitWriteFailed when the output could not be written
  std::string error;        // one line when !ok
  GltfStats stats;
};

// "textures: 5 found, 2 converted from TGA, 1 missing: HORSE.JPG" (3ds2gltf -v, per file);
// "" when the file names no texture.
std::string textureSummary(const GltfStats& stats);

// Writes `scene` to `out` (.glb when options.binary). `source_3ds[i]` (may be shorter, or hold
// null) is stored as extras.phong.source_3ds of material i. Warnings go to diag.
GltfWriteResult writeGltf(const Scene& scene, const std::vector<nlohmann::json>& source_3ds,
                          const std::filesystem::path& out, const GltfOptions& options, Diagnostics& diag);

// Reads a .gltf / .glb written by writeGltf and returns its materials from extras.phong
// (materialFromJson), in order. A material without extras.phong is an error.
bool readGltfPhongMaterials(const std::filesystem::path& file, std::vector<Material>& out,
                            std::string& error);

// The glTF values of one material, exposed for tests and docs/GLTF.md.
struct PbrApprox {
  float base_color[4];  // linear RGB + alpha
  float roughness;
  float metallic;
  float specular_factor;    // KHR_materials_specular
  float specular_color[3];  // linear, ≥ 0 (above 1 where the fitted factors need it)
  float emissive[3];        // linear, [0,1]
  bool blend;               // alphaMode BLEND
};
PbrApprox pbrApproximation(const Material& m, PbrMode mode = PbrMode::Fitted);
// The same values as the glTF BRDF's parameters: the material writeGltf writes for `m` when it
// has no maps, as readGltfScene reads it back (pbrApproximation's factors; ior 1.5, the default
// of a file without KHR_materials_ior). `phong3ds compare` shades it beside the Phong law.
GltfPbr writtenGltfPbr(const Material& m, PbrMode mode = PbrMode::Fitted);
// The glTF BRDF's parameters of written values (ior 1.5: no KHR_materials_ior is written).
GltfPbr gltfPbrOf(const PbrApprox& p);

// sRGB EOTF (IEC 61966-2-1): display value in [0,1] → linear.
double srgbToLinear(double c);
// Roughness for a Blinn–Phong-equivalent exponent n_B: α = sqrt(2 / (n_B + 2)), r = sqrt(α).
double roughnessFromBlinnExponent(double n_B);

// `m` as a reader of our file shades it when it has no maps (gltf/gltf_reader.h): the same
// material with Material::gltf = writtenGltfPbr(m, mode), and opacity the base colour's alpha
// under BLEND, else 1: the glTF side of figure 8, `phong3ds compare` and `bench look`.
Material writtenGltfMaterial(const Material& m, PbrMode mode = PbrMode::Fitted);

// A light's colour × multiplier as 3ds2gltf writes it (gltf/light.cpp). 3ds Max lights in
// display values (D = Dl·Dm·cos), a viewer in linear ones, so with m the largest channel the
// written colour is lin(c / m) per channel and the intensity scales with lin(m): `color` and
// `scale` here (white and 0 for a black or non-finite light).
struct LinearLight {
  glm::dvec3 color{1.0};
  double scale = 0.0;
  glm::dvec3 value() const { return color * scale; }  // the linear colour × intensity
};
LinearLight linearLight(glm::vec3 display);

// The scene a reader of our converted file shades, for the glTF side of a comparison with the
// Phong render of `phong`: every material as writtenGltfMaterial(m, mode), and every light's colour
// and the ambient as linearLight makes them (the ambient as if it were a light: 3ds Max's 0.1 grey
// is a display value, lin(0.1) = 0.01 in a viewer). `phong3ds compare`, `bench look`, figure 8 and
// the fit (pbrfit) all light the glTF side so.
Scene writtenGltfScene(const Scene& phong, PbrMode mode = PbrMode::Fitted);

}  // namespace p3ds
