#pragma once
// The canonical scene: what the tracer renders and the glTF writer writes. Built from a scene
// JSON file (scene/scene_json.h, docs/SCENE.md) or from a .3ds file (scene/from3ds.h).
// Neither consumer sees the reader's raw types.
//
// Coordinates: right-handed, world units. Scenes from JSON are Y-up (as the scene file's camera,
// docs/SCENE.md); scenes from .3ds keep the file's Z-up coordinates, and `up_axis` says which, so the glTF
// writer turns Z-up into Y-up and the tracer's fitted camera uses the right up vector.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/keyframer.h"
#include "model/material.h"

namespace p3ds {

enum class UpAxis { Y, Z };

// Where the tracer evaluates the law on a triangle mesh (docs/MODEL.md §17): at every hit (Pixel,
// Phong shading), or at the vertices with the result interpolated across each triangle (Vertex,
// Gouraud shading, as fixed-function OpenGL lit). Spheres and boxes have no vertices: always per
// pixel.
enum class Shading { Pixel, Vertex };

struct CameraDesc {
  glm::vec3 eye{0.0f, 0.0f, 4.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_deg = 35.0f;  // vertical field of view
  // From a .3ds: the camera object's name (its keyframer nodes are `name` and `name.target`,
  // which move it when the file is animated) and its roll about the view direction.
  std::string name;
  float roll_deg = 0.0f;
};

struct ImageDesc {
  int width = 512, height = 512;
  int spp = 16;                // samples per pixel (stratified, fixed seed)
  glm::vec3 background{0.2f};  // display RGB
  bool checker = false;        // checkered background (sample slot's Background button)
};

struct LightDesc {
  enum class Type { Point, Directional };
  Type type = Type::Point;
  glm::vec3 position{0.0f};                // point lights
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // directional: the direction the light travels
  glm::vec3 color{1.0f};                   // colour × multiplier; no distance attenuation
  // From a .3ds: the light object's name (its keyframer node's too), and a spot light's cone
  // (full angles, as 3ds stores them) and target point. The tracer lights a spot as a point
  // light; the glTF carries the cone (docs/GLTF.md §7).
  std::string name;
  struct Spot {
    glm::vec3 target{0.0f};
    float hotspot_deg = 0.0f, falloff_deg = 0.0f;
  };
  std::optional<Spot> spot;
};

// Indexed triangle mesh, split into primitives by material. Vertices are unique per
// (position, normal, uv) so each attribute array has one entry per vertex.
struct TriMesh {
  std::string name;
  std::vector<glm::vec3> positions;  // world space (the .3ds POINT_ARRAY convention)
  std::vector<glm::vec3> normals;    // unit length, from smoothing groups
  std::vector<glm::vec2> uvs;        // empty, or one per vertex; 3ds convention (V up)
  std::vector<uint32_t> indices;     // 3 per triangle
  struct Primitive {
    int material = -1;         // index into Scene::materials
    uint32_t first_index = 0;  // offset into indices
    uint32_t index_count = 0;
  };
  std::vector<Primitive> primitives;
  std::optional<std::array<float, 12>> matrix;  // the .3ds MESH_MATRIX (local→world), informational
};

struct ObjectDesc {
  enum class Type { Sphere, Box, Mesh };
  Type type = Type::Sphere;
  int material = -1;  // index into Scene::materials (spheres, boxes)
  glm::vec3 center{0.0f};
  float radius = 1.0f;           // sphere
  glm::vec3 size{1.0f};          // box edge lengths
  glm::vec3 rotation_deg{0.0f};  // box: rotations about X, then Y, then Z (degrees)
  int mesh = -1;                 // index into Scene::meshes
};

// A keyframer node (.3ds KFDATA, docs/MODEL.md §13): the hierarchy that places mesh instances,
// cameras and lights, and its tracks. Built by scene/from3ds.h; a scene without nodes is drawn
// as its meshes are stored.
struct SceneNode {
  enum class Kind { Group, Mesh, Camera, CameraTarget, Light, LightTarget };
  Kind kind = Kind::Group;
  // "name" or "name.instance" (an instanced mesh); a dummy ($$$DUMMY) is named by its instance name.
  std::string name;
  int parent = -1;  // index into Scene::nodes (always a lower index), −1 = root
  int mesh = -1;    // Kind::Mesh: index into Scene::meshes; several nodes may share one mesh
  glm::dvec3 pivot{0.0};
  // Position, rotation, scale. Camera, light and target nodes use the position only: their
  // matrix is W_parent · T(pos) (model/keyframer.h).
  NodeTracks tracks;
  // Camera nodes: the roll about the view direction, degrees (empty: the camera's own roll).
  ScalarTrack roll;
};

struct Scene {
  CameraDesc camera;
  bool has_camera = true;  // false: the tracer fits a three-quarter view to the bounds
  ImageDesc image;
  glm::vec3 ambient{0.0f};  // scene ambient light (display RGB)
  bool shadows = true;
  Shading shading = Shading::Pixel;  // meshes only
  bool term_ambient = true, term_diffuse = true, term_specular = true;
  std::vector<LightDesc> lights;  // empty from a .3ds without lights: the tracer adds a key light
  std::vector<Material> materials;
  std::vector<TriMesh> meshes;
  std::vector<ObjectDesc> objects;
  std::vector<SceneNode> nodes;             // empty: no keyframer (meshes drawn as stored)
  int32_t first_frame = 0, last_frame = 0;  // the keyframer's segment (KFSEG), frames
  UpAxis up_axis = UpAxis::Y;
  float master_scale = 1.0f;  // .3ds MASTER_SCALE (file units per... as stored; see from3ds.h)
  std::string source_dir;     // folder of the scene file: relative texture names resolve here
};

}  // namespace p3ds
