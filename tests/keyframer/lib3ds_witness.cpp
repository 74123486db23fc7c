#include "lib3ds_witness.h"

#include <lib3ds/file.h>
#include <lib3ds/matrix.h>
#include <lib3ds/mesh.h>
#include <lib3ds/node.h>
#include <lib3ds/vector.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>

namespace p3ds::test {

void Box::add(const glm::dvec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}
void Box::add(const Box& b) {
  if (b.empty()) return;
  add(b.lo);
  add(b.hi);
}
double Box::diagonal() const { return empty() ? 0.0 : glm::length(hi - lo); }

namespace {

KeySpline splineOf(const Lib3dsTcb& tcb) {
  KeySpline s;
  s.frame = tcb.frame;
  s.tension = tcb.tens;
  s.continuity = tcb.cont;
  s.bias = tcb.bias;
  s.ease_to = tcb.ease_to;
  s.ease_from = tcb.ease_from;
  return s;
}
VectorTrack copyTrack(const Lib3dsLin3Track& t) {
  VectorTrack out;
  out.mode = trackModeFromFlags(static_cast<uint16_t>(t.flags));
  for (const Lib3dsLin3Key* k = t.keyL; k; k = k->next) {
    out.keys.push_back({splineOf(k->tcb), glm::dvec3(k->value[0], k->value[1], k->value[2])});
  }
  return out;
}
RotationTrack copyTrack(const Lib3dsQuatTrack& t) {
  RotationTrack out;
  out.mode = trackModeFromFlags(static_cast<uint16_t>(t.flags));
  for (const Lib3dsQuatKey* k = t.keyL; k; k = k->next) {
    RotationKey key;
    key.spline = splineOf(k->tcb);
    key.angle = k->angle;
    key.axis = glm::dvec3(k->axis[0], k->axis[1], k->axis[2]);
    out.keys.push_back(key);
  }
  return out;
}

void collect(Lib3dsNode* node, int parent, std::vector<WitnessNode>& out,
             std::map<const Lib3dsNode*, int>& index) {
  for (; node; node = node->next) {
    WitnessNode w;
    w.node_id = node->node_id;
    w.parent = parent;
    w.name = node->name;
    switch (node->type) {
      case LIB3DS_OBJECT_NODE:
        w.kind = WitnessNode::Kind::Object;
        w.instance = node->data.object.instance;
        w.pivot =
            glm::dvec3(node->data.object.pivot[0], node->data.object.pivot[1], node->data.object.pivot[2]);
        w.tracks.position = copyTrack(node->data.object.pos_track);
        w.tracks.rotation = copyTrack(node->data.object.rot_track);
        w.tracks.scale = copyTrack(node->data.object.scl_track);
        break;
      case LIB3DS_CAMERA_NODE:
        w.kind = WitnessNode::Kind::Camera;
        w.tracks.position = copyTrack(node->data.camera.pos_track);
        break;
      case LIB3DS_TARGET_NODE:
        w.kind = WitnessNode::Kind::Target;
        w.tracks.position = copyTrack(node->data.target.pos_track);
        break;
      case LIB3DS_LIGHT_NODE:
        w.kind = WitnessNode::Kind::Light;
        w.tracks.position = copyTrack(node->data.light.pos_track);
        break;
      case LIB3DS_SPOT_NODE:
        w.kind = WitnessNode::Kind::Spot;
        w.tracks.position = copyTrack(node->data.spot.pos_track);
        break;
      default:
        w.kind = WitnessNode::Kind::Ambient;
        break;
    }
    const int self = static_cast<int>(out.size());
    index[node] = self;
    out.push_back(w);
    collect(node->childs, self, out, index);
  }
}

}  // namespace

Lib3dsWitness::Lib3dsWitness(const std::string& path) {
  file_ = lib3ds_file_load(path.c_str());
  if (!file_) return;
  for (Lib3dsMesh* m = file_->meshes; m; m = m->next) {
    WitnessMesh wm;
    wm.name = m->name;
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k < 3; ++k) wm.matrix[size_t(3 * c + k)] = m->matrix[c][k];
    }
    for (Lib3dsDword f = 0; f < m->faces; ++f) {
      for (int v = 0; v < 3; ++v) {
        const Lib3dsWord i = m->faceL[f].points[v];
        if (i < m->points) {
          const float* p = m->pointL[i].pos;
          wm.face_points.emplace_back(p[0], p[1], p[2]);
        }
      }
    }
    meshes_.push_back(std::move(wm));
  }
  std::map<const Lib3dsNode*, int> index;
  collect(file_->nodes, -1, nodes_, index);
  for (WitnessNode& n : nodes_) {
    if (n.kind != WitnessNode::Kind::Object) continue;
    for (size_t m = 0; m < meshes_.size(); ++m) {
      if (meshes_[m].name == n.name) {
        n.mesh = static_cast<int>(m);
        break;
      }
    }
  }
}

Lib3dsWitness::~Lib3dsWitness() {
  if (file_) lib3ds_file_free(file_);
}

int Lib3dsWitness::segmentFrom() const { return file_->segment_from; }
int Lib3dsWitness::segmentTo() const { return file_->segment_to; }

std::vector<InstanceBox> Lib3dsWitness::boxesAt(double frame) {
  lib3ds_file_eval(file_, static_cast<Lib3dsFloat>(frame));
  std::vector<InstanceBox> out;
  // Walk lib3ds' tree in the same order as collect() so that the boxes follow nodes().
  std::vector<Lib3dsNode*> order;
  std::function<void(Lib3dsNode*)> walk = [&](Lib3dsNode* n) {
    for (; n; n = n->next) {
      order.push_back(n);
      walk(n->childs);
    }
  };
  walk(file_->nodes);
  for (Lib3dsNode* n : order) {
    if (n->type != LIB3DS_OBJECT_NODE) continue;
    Lib3dsMesh* mesh = lib3ds_file_mesh_by_name(file_, n->name);
    if (!mesh) continue;
    Lib3dsMatrix inv;
    lib3ds_matrix_copy(inv, mesh->matrix);
    if (!lib3ds_matrix_inv(inv)) continue;
    Lib3dsMatrix m;
    lib3ds_matrix_copy(m, n->matrix);
    Lib3dsVector minus_pivot = {-n->data.object.pivot[0], -n->data.object.pivot[1], -n->data.object.pivot[2]};
    lib3ds_matrix_translate(m, minus_pivot);
    lib3ds_matrix_mult(m, inv);
    InstanceBox ib;
    ib.node_id = n->node_id;
    ib.name = n->name;
    ib.instance = n->data.object.instance;
    for (Lib3dsDword f = 0; f < mesh->faces; ++f) {
      for (int v = 0; v < 3; ++v) {
        const Lib3dsWord i = mesh->faceL[f].points[v];
        if (i >= mesh->points) continue;
        Lib3dsVector p;
        lib3ds_vector_transform(p, m, mesh->pointL[i].pos);
        ib.box.add(glm::dvec3(p[0], p[1], p[2]));
      }
    }
    out.push_back(std::move(ib));
  }
  return out;
}

std::vector<double> comparisonFrames(int from, int to) {
  std::vector<double> frames;
  for (int k = 0; k <= 3; ++k) frames.push_back(std::round(from + (to - from) * k / 3.0));
  return frames;
}

std::vector<std::string> corpusFiles(const std::string& corpus_dir) {
  std::vector<std::string> files;
  namespace fs = std::filesystem;
  if (!fs::exists(corpus_dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(corpus_dir)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".3ds" || e.path().filename() == "testFormatDetection") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace p3ds::test
