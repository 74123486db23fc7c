#pragma once
// lib3ds 1.3 as a witness for the keyframer (tests only). Loads a .3ds file with lib3ds, evaluates
// its keyframer with lib3ds_file_eval and places each mesh instance by
//   node matrix · T(−pivot) · inverse(mesh matrix)
// over the points its faces use (lib3ds' 3dsplay draws meshes this way). Also copies lib3ds'
// nodes and keys into the canonical track types, so the model's evaluation can be run on
// exactly the keys lib3ds read.
#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "model/keyframer.h"

struct Lib3dsFile;

namespace p3ds::test {

struct Box {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
  void add(const glm::dvec3& p);
  void add(const Box& b);
  bool empty() const { return !(lo.x <= hi.x); }
  double diagonal() const;
};

// One mesh instance: the object node that draws a mesh, and where its points are at a frame.
struct InstanceBox {
  int node_id = 0;
  std::string name, instance;  // NODE_HDR name (= the mesh's name), INSTANCE_NAME
  Box box;
};

// A keyframer node as lib3ds read it, in canonical form.
struct WitnessNode {
  enum class Kind { Object, Camera, Target, Light, Spot, Ambient };
  Kind kind = Kind::Object;
  int node_id = 0;
  int parent = -1;  // index into the node list, −1 = root
  std::string name, instance;
  glm::dvec3 pivot{0.0};
  NodeTracks tracks;  // camera / target / light nodes: position only
  // The mesh this object node draws (by name), or −1.
  int mesh = -1;
};

struct WitnessMesh {
  std::string name;
  std::array<float, 12> matrix{};       // MESH_MATRIX as stored
  std::vector<glm::dvec3> face_points;  // the stored points that faces use
};

class Lib3dsWitness {
 public:
  explicit Lib3dsWitness(const std::string& path);  // ok() false when lib3ds cannot read it
  ~Lib3dsWitness();
  Lib3dsWitness(const Lib3dsWitness&) = delete;
  Lib3dsWitness& operator=(const Lib3dsWitness&) = delete;

  bool ok() const { return file_ != nullptr; }
  int segmentFrom() const;
  int segmentTo() const;
  // lib3ds' placement of every object node that names a mesh, at `frame`.
  std::vector<InstanceBox> boxesAt(double frame);
  const std::vector<WitnessNode>& nodes() const { return nodes_; }
  const std::vector<WitnessMesh>& meshes() const { return meshes_; }

 private:
  Lib3dsFile* file_ = nullptr;
  std::vector<WitnessNode> nodes_;
  std::vector<WitnessMesh> meshes_;
};

// The four frames the differential tests compare: first, ⅓, ⅔ and last of the segment,
// rounded to whole frames.
std::vector<double> comparisonFrames(int from, int to);

// Every file under the corpus folder whose name ends in .3ds (any case) or is
// testFormatDetection, sorted.
std::vector<std::string> corpusFiles(const std::string& corpus_dir);

}  // namespace p3ds::test
