#pragma once
// glTF 2.0 (.gltf or .glb) → canonical Scene for the previewer (`phong3ds render FILE.gltf`):
// any conforming file — our writer's, Assimp's, Blender's. docs/GLTF.md §8 lists what is read.
//
//  - Meshes: every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; indexed or not,
//    any accessor component type glTF allows, byte strides, normalized integers, sparse
//    accessors) of every node of the default scene (or of every root node when the file has no
//    scene), placed by the node's world matrix (matrix or TRS, accumulated through the
//    hierarchy); positions and normals in world space (normals by the inverse transpose), the
//    winding reversed where the matrix mirrors. Primitives without NORMAL get flat normals (the
//    specification's rule). Points and lines are skipped with a warning.
//  - Materials: pbrMetallicRoughness factors, KHR_materials_specular, KHR_materials_ior,
//    emissiveFactor, alphaMode BLEND (base colour alpha as opacity), doubleSided → GltfPbr; a
//    material with extras.phong (docs/GLTF.md §3) also carries its exact Phong material, and
//    `law` chooses which one the tracer shades. The base colour texture (an image file, not an
//    embedded one) goes to maps[Diffuse], its KHR_texture_transform baked into the UVs.
//  - Camera: the first node with a perspective camera (eye at its origin, looking down its −Z,
//    +Y up, yfov); otherwise has_camera is false and the caller fits the default view.
//  - Lights: KHR_lights_punctual directional lights (colour × intensity / π, the tracer's light
//    unit, docs/MODEL.md §15); point and spot lights are skipped with a warning (the tracer's
//    lights have no distance falloff).
// Errors (unparsable file, an accessor or buffer out of bounds, an index past the vertices) are
// reported in diag as one line naming the file, and the function returns false.
#include <filesystem>

#include "core/diag.h"
#include "scene/scene.h"

namespace p3ds {

// Which law a material that carries both extras.phong and PBR is shaded with.
enum class GltfLaw {
  Phong,  // the default: Phong where extras.phong is present, the glTF BRDF elsewhere
  Gltf,   // the glTF BRDF everywhere
};

bool readGltfScene(const std::filesystem::path& file, GltfLaw law, Scene& out, Diagnostics& diag);

}  // namespace p3ds
