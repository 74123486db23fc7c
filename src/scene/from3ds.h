#pragma once
// .3ds / .mli (raw::File) → canonical Scene.
//
// Contract (the meaning of each chunk: docs/FORMAT_3DS.md):
//  - Materials: every MAT_ENTRY of the file, in file order, used by a mesh or not, through
//    import/material.h mapMaterial. Duplicate names are all kept (each is written); a material
//    group naming a duplicated material uses the FIRST entry of that name (lib3ds's
//    lib3ds_file_material_by_name rule), with a warning. A group name that matches no entry
//    exactly but matches one case-insensitively uses it (warning); no match at all → default.
//  - Faces in no material group, or in a group whose material is unknown, get the default
//    material kDefaultMaterialName: a new 3ds Max Standard material (model/material.h
//    defaults: 0.588 grey ambient/diffuse, 0.9 grey specular, level 0). It is appended to
//    Scene::materials only when some face needs it. A face listed by several groups: the last
//    group wins (as every repeated chunk).
//  - Meshes: each named object with faces becomes one TriMesh + one ObjectDesc (Type::Mesh),
//    split into one primitive per material, primitives in order of first use by face index,
//    faces in file order within a primitive (groups need not be contiguous).
//  - Normals from SMOOTH_GROUP by scene/smoothing_normals.h (corner-angle weighted sums over
//    the faces sharing a group bit; mask 0 faceted; vertices split per (point, normal)); a face
//    whose material is MAT_SHADING flat (Material::faceted) counts as mask 0. Degenerate faces
//    (as smoothing_normals.h defines them) are dropped and counted.
//  - Positions are POINT_ARRAY as stored: already world space. MESH_MATRIX is copied into
//    TriMesh::matrix for information and never applied. Coordinates stay Z-up
//    (Scene::up_axis = Z); the glTF writer turns them Y-up. Lengths are file units:
//    MASTER_SCALE is recorded in Scene::master_scale (default 1) and not applied, because the
//    readers disagree on its meaning (Assimp divides by it, three.js multiplies).
//  - UVs: TEX_VERTS kept in the 3ds convention (V up); dropped with a warning when their count
//    differs from the point count; non-finite ones become 0 (warned).
//  - Lights: N_DIRECT_LIGHT not DL_OFF → point light at its position (a spot becomes a point
//    light, warned), colour = resolved colour (default white) × DL_MULTIPLIER (default 1).
//    Scene ambient = AMBIENT_LIGHT's colour (default 0).
//  - Camera: the first N_CAMERA → eye, target, up = +Z rolled by roll_deg about the view
//    direction; fov_deg (vertical) = 2·atan(18 mm / lens) — 3ds Max's 36 mm horizontal
//    aperture, and the scene's image is square (512×512), so vertical = horizontal. A lens ≤ 0 or
//    non-finite keeps the default 35° (warned). No camera → has_camera = false.
//  - No NaN/Inf anywhere in the result.
#include <cstddef>
#include <vector>

#include "core/diag.h"
#include "reader/raw3ds.h"
#include "scene/scene.h"

namespace p3ds {

inline constexpr const char* kDefaultMaterialName = "3ds Max default";

struct From3dsStats {
  size_t objects = 0;           // NAMED_OBJECTs seen
  size_t meshes = 0;            // TriMeshes made
  size_t faces_in = 0;          // FACE_ARRAY entries read
  size_t faces_degenerate = 0;  // dropped
  size_t triangles = 0;         // written
  size_t vertices = 0;          // output vertices (after splitting)
  size_t default_material_faces = 0;
};

struct From3dsResult {
  Scene scene;
  // Per Scene::materials entry: index into raw::File::materials, or -1 for the default material.
  std::vector<int> material_source;
  From3dsStats stats;
};

// Never fails: bad data is dropped with diagnostics (which name object and problem).
From3dsResult sceneFrom3ds(const raw::File& file, Diagnostics& diag);
// The same from a file that is not needed afterwards: each mesh's raw arrays are freed as soon
// as its TriMesh is built, so a large file's raw and canonical meshes are not held both at once
// (3ds2gltf's peak memory). Everything else of the file is kept until the call returns.
From3dsResult sceneFrom3ds(raw::File&& file, Diagnostics& diag);

// The keyframer's nodes into scene.nodes (called by sceneFrom3ds after the meshes; docs/MODEL.md
// §13.5): nodes in parent-first order; a node's id is its NODE_ID or its index in the file; a
// node without NODE_HDR, and the ambient node, are left out; a parent id of 0xFFFF, naming no
// node, naming the node itself or closing a loop makes a root (warned); an object node names
// its mesh ("name" or "name.instance"), a dummy ($$$DUMMY) is a group named by its instance
// name, a node naming no mesh is a group; keys with non-finite values are dropped (warned);
// KFSEG gives Scene::first_frame / last_frame. A mesh node without rotation and scale tracks
// takes them (and its position, if it has none) from MESH_MATRIX; a mesh no node draws, in a
// file whose nodes draw others, gets a node that keeps it where its points are stored.
void nodesFrom3ds(const raw::File& file, Scene& scene, Diagnostics& diag);

}  // namespace p3ds
