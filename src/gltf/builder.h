#pragma once
// The glTF writer's internal state (not installed, not included outside src/gltf): one Builder
// per writeGltf call, its steps in the files of the pipeline —
//   material.cpp  PBR approximation, extras.phong, the lossy steps' warnings
//   image.cpp     texture files → images (copied or embedded), samplers, texture transforms
//   mesh.cpp      TriMesh → mesh, primitives, attributes (axis swap, V flip, baked UV sets)
//   node.cpp      the nodes: per mesh and the camera, or the keyframer's hierarchy (poses.h)
//   animation.cpp the keyframer's motion sampled into one animation
//   stream.cpp    buffer views (streamed to the .bin, or staged for the .glb), accessor bounds
//   json.cpp      the JSON values tinygltf would write, UTF-8 and URI text
//   write.cpp     the model assembled, serialised (.gltf, or the GLB container), committed
//   read.cpp      the module's glTF loader (loadModel), extras.phong read back
//   read_scene.cpp any glTF → Scene for the previewer (gltf_reader.h), its accessors through
//                 accessor_reader.h
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/paths.h"
#include "gltf/gltf_writer.h"
#include "gltf/tinygltf.h"
#include "image/texconv.h"
#include "model/mapping.h"

namespace p3ds::gltf {

class ScenePoses;

// read.cpp: `file` (.gltf or .glb) through tinygltf's loader, images neither kept nor decoded;
// false with a one-line reason ("cannot open: …", "invalid glTF: …") in `error`.
bool loadModel(const std::filesystem::path& file, tinygltf::Model& model, std::string& error);

// json.cpp. Names in a .3ds are arbitrary bytes; glTF JSON must be UTF-8 (and nlohmann's dump
// throws on anything else): every string goes through utf8 (schema/json_text.h jsonText: valid
// UTF-8 kept, other bytes read as Latin-1).
std::string utf8(const std::string& s);
// `j` as tinygltf would write it after storing it as a tinygltf::Value, normalised in place;
// false when tinygltf would drop it (a null).
bool asTinygltfWritesIt(nlohmann::json& j);
// A tinygltf::Value as JSON (for reading extras back).
nlohmann::json fromValue(const tinygltf::Value& v);
tinygltf::Value numArray(std::initializer_list<double> xs);
// Percent-encoding of a file name for a glTF uri (RFC 3986 unreserved characters kept).
std::string uriEncode(const std::string& s);

struct PendingFile {
  std::unique_ptr<AtomicFile> file;
};

// Hidden like the nlohmann::json of write.cpp, which tinygltf's implementation includes under
// "visibility push(hidden)"; the class holds json members and is never exported anyway.
class __attribute__((visibility("hidden"))) Builder {
 public:
  Builder(const Scene& scene, const std::vector<nlohmann::json>& source, const std::filesystem::path& out,
          const GltfOptions& opt, Diagnostics& diag)
      : scene_(scene), source_(source), out_(out), opt_(opt), diag_(diag) {}

  GltfWriteResult run();  // write.cpp: the model, then serialise and commit

 private:
  // The binary buffer is never held whole in memory (a 70k-face file's 5 MB buffer cost a
  // zero-fill, page faults on first touch and a copy into the file). Each view is produced by
  // `fill` into a staging block reused from view to view, then: .gltf — written to the .bin at
  // once; .glb — produced again after the JSON, since the BIN chunk comes last. `direct` views
  // (bytes already in memory and alive until run() ends) are written from there.
  // stream.cpp: buffer views, their staging and accessor bounds.
  using ViewFill = std::function<void(uint8_t*)>;
  // Adds a buffer view of `bytes` at the next 4-aligned offset. If need_bytes, *produced points
  // at its bytes until the next addView (for accessor bounds).
  size_t addView(size_t bytes, int target, const uint8_t* direct, ViewFill fill, bool need_bytes = false,
                 const uint8_t** produced = nullptr);
  const uint8_t* produce(size_t bytes, const ViewFill& fill);
  bool writeGlbViews(AtomicFile& f);
  size_t binPadded() const { return (bin_size_ + 3) & ~size_t{3}; }
  std::filesystem::path binPath() const { return out_.parent_path() / (out_.stem().string() + ".bin"); }
  int addAccessorVec(size_t view, int type, size_t count, const float* data, int comps);
  // image.cpp: the lookup of each texture name, once per file; the images of a format glTF does
  // not carry converted to PNG before the materials are built, all in one run of the helper
  // (prepareTextures); the image of a texture file (-1: left out, with a warning), and a texture
  // of it with its sampler and UV transform into `info`.
  const TextureLookup& lookup(const std::string& name);
  void prepareTextures();
  void missing(const std::string& name);
  int addImage(const std::string& name, const std::string& where, const std::string& channel);
  int addTexture(const TextureMap& map, const std::string& where, const std::string& channel,
                 tinygltf::TextureInfo& info);
  void addMaterial(size_t i);  // material.cpp
  // mesh.cpp: the glTF mesh of TriMesh i, its points through `object` first (none: as stored);
  // −1 when it has no triangles. addMesh: that mesh on a root node of its own.
  int addMeshData(size_t i, const std::optional<glm::dmat4>& object);
  void addMesh(size_t i);
  // node.cpp: the box of every stored point of the scene's meshes (lo > hi when there are none),
  // computed once; the camera's far plane and the lights' reference distance use it.
  struct PointsBox {
    glm::dvec3 lo, hi;
    bool empty() const { return !(lo.x <= hi.x); }
  };
  const PointsBox& pointsBox();
  // node.cpp: a perspective camera of the scene's field of view, zfar = 2 · far.
  int addCameraObject(double far);
  void addCamera();  // the scene's camera on a root node
  void addNodes();   // the keyframer's nodes (camera, lights), then their animation
  // light.cpp: scene light i as a KHR_lights_punctual light (its index); a light on a node; the
  // lights no keyframer node places (all of them when poses is null), each on a root node.
  int addLightObject(size_t i);
  void attachLight(tinygltf::Node& node, int light);
  void addFreeLights(const ScenePoses* poses);
  // animation.cpp: the motion sampled at `frames` (ScenePoses::sampleFrames); scene node i is
  // glTF node base + i, aim j (ScenePoses::aims) glTF node aimed[j].
  void addAnimation(const ScenePoses& poses, const std::vector<int32_t>& frames, int base,
                    const std::vector<int>& aimed);
  bool fail(ExitCode code, std::string msg) {
    result_.ok = false;
    result_.code = code;
    result_.error = std::move(msg);
    return false;
  }

  struct PendingView {
    size_t bytes, pad;  // pad: zero bytes before it (4-byte alignment)
    const uint8_t* direct;
    ViewFill fill;
  };

  const Scene& scene_;
  const std::vector<nlohmann::json>& source_;
  std::filesystem::path out_;
  const GltfOptions& opt_;
  Diagnostics& diag_;
  tinygltf::Model model_;
  size_t bin_size_ = 0;                   // end of the last view
  std::vector<PendingView> views_;        // .glb: views to produce after the JSON
  std::unique_ptr<AtomicFile> bin_file_;  // .gltf: the .bin, written view by view
  bool write_ok_ = true;
  std::unique_ptr<uint8_t[]> stage_;
  size_t stage_cap_ = 0;
  std::set<std::string> ext_used_;
  std::map<std::string, int> image_by_path_;  // resolved path → image index (or -1: unusable)
  std::map<std::string, TextureLookup> lookup_by_name_;
  std::map<std::string, TexconvResult> converted_;  // resolved path → the helper's PNG
  std::set<std::string> found_names_, missing_names_;
  std::map<std::string, std::string> copied_name_;  // output file name → source path
  std::map<int, int> sampler_by_wrap_;
  std::vector<PendingFile> pending_;               // images to commit (gltf)
  std::vector<std::vector<uint8_t>> image_bytes_;  // glb: image bytes until the BIN chunk is written
  std::vector<bool> mat_has_texture_;
  std::vector<nlohmann::json> material_extras_;    // materials[i].extras, as tinygltf would write them
  std::map<size_t, std::vector<UvAffine>> bakes_;  // material → affines of TEXCOORD_1, _2, ...
  size_t current_material_ = 0;
  std::map<std::string, int> baked_accessor_;
  std::vector<int> root_nodes_;  // the scene's nodes
  std::optional<PointsBox> points_box_;
  std::deque<std::vector<float>> anim_data_;  // animation times and values, alive until the views are written
  GltfWriteResult result_;
};

}  // namespace p3ds::gltf
