// N_TRI_OBJECT: points, faces with their material and smoothing groups, UVs, the matrix; the
// cross-chunk checks once the whole object is known (docs/FORMAT_3DS.md, meshes).
#include <array>

#include "reader/chunk_ids.h"
#include "reader/read_parts.h"

namespace p3ds::read3ds_detail {

using namespace chunk;

namespace {

// FACE_ARRAY and its sub-chunks, which refer to the faces just read.
void faceArray(Walker& w, const Chunk& fc, raw::Mesh& m) {
  Cursor cur = w.payload(fc);
  uint16_t n = 0;
  bool ok = false;
  const size_t k = checkedCount(cur, 8, n, ok);
  if (!ok)
    w.error(fc.start, "face count " + std::to_string(n) + " needs " + std::to_string(size_t{n} * 8) +
                          " bytes, chunk holds " + std::to_string(cur.left()) + "; read " +
                          std::to_string(k));
  cur.array(m.faces, k);
  // A repeated FACE_ARRAY replaces the faces and everything that refers to them.
  m.groups.clear();
  m.smoothing.clear();
  m.boxmap.clear();
  const size_t nfaces = m.faces.size();
  w.walk(cur.pos(), fc.end, [&](const Chunk& c) {
    Cursor sc = w.payload(c);
    switch (c.id) {
      case MSH_MAT_GROUP: {
        raw::MaterialGroup g;
        sc.str(g.material);
        uint16_t gn = 0;
        bool gok = false;
        const size_t gk = checkedCount(sc, 2, gn, gok);
        if (!gok)
          w.error(c.start, "group face count " + std::to_string(gn) + " exceeds the bytes present; read " +
                               std::to_string(gk));
        sc.array(g.faces, gk);
        const auto kept_end =
            std::remove_if(g.faces.begin(), g.faces.end(), [nfaces](uint16_t fi) { return fi >= nfaces; });
        const auto bad = static_cast<size_t>(g.faces.end() - kept_end);
        g.faces.erase(kept_end, g.faces.end());
        if (bad)
          w.error(c.start, std::to_string(bad) + " face index(es) of group \"" + g.material +
                               "\" out of range (" + std::to_string(nfaces) + " faces); dropped");
        m.groups.push_back(std::move(g));
        break;
      }
      case SMOOTH_GROUP: {
        if (sc.left() / 4 < nfaces) {
          w.error(c.start, "smoothing groups for " + std::to_string(sc.left() / 4) + " face(s), mesh has " +
                               std::to_string(nfaces) + "; ignored");
          break;
        }
        sc.array(m.smoothing, nfaces);
        break;
      }
      case MSH_BOXMAP: {
        m.boxmap.clear();
        for (int i = 0; i < 6; ++i) {
          std::string s;
          if (!sc.str(s)) break;
          m.boxmap.push_back(std::move(s));
        }
        if (m.boxmap.size() != 6)
          w.warn(c.start, "box map with " + std::to_string(m.boxmap.size()) + " name(s) instead of 6");
        break;
      }
      default:
        break;
    }
  });
}

// Cross-chunk checks once the whole N_TRI_OBJECT is known (its children come in any order).
void finishMesh(Walker& w, const Chunk& mc, raw::Mesh& m) {
  const size_t np = m.points.size();
  if (!m.uvs.empty() && m.uvs.size() != np) {
    w.warn(mc.start, std::to_string(m.uvs.size()) + " UV(s) for " + std::to_string(np) + " point(s); " +
                         (m.uvs.size() > np ? "extra ones dropped" : "UVs dropped"));
    if (m.uvs.size() > np)
      m.uvs.resize(np);
    else
      m.uvs.clear();
  }
  // Drop faces whose indices are out of range, renumbering the groups and smoothing groups.
  const bool all_valid = std::all_of(m.faces.begin(), m.faces.end(),
                                     [np](const raw::Face& f) { return f.a < np && f.b < np && f.c < np; });
  if (all_valid) return;
  std::vector<int64_t> remap(m.faces.size(), -1);
  size_t kept = 0;
  for (size_t i = 0; i < m.faces.size(); ++i) {
    const raw::Face& f = m.faces[i];
    if (f.a < np && f.b < np && f.c < np) {
      remap[i] = static_cast<int64_t>(kept);
      m.faces[kept] = f;
      if (!m.smoothing.empty()) m.smoothing[kept] = m.smoothing[i];
      ++kept;
    }
  }
  if (kept != m.faces.size()) {
    w.error(mc.start, std::to_string(m.faces.size() - kept) + " face(s) with a point index out of range (" +
                          std::to_string(np) + " points); dropped");
    m.faces.resize(kept);
    if (!m.smoothing.empty()) m.smoothing.resize(kept);
    for (auto& g : m.groups) {
      std::vector<uint16_t> nf;
      nf.reserve(g.faces.size());
      for (uint16_t fi : g.faces)
        if (remap[fi] >= 0) nf.push_back(static_cast<uint16_t>(remap[fi]));
      g.faces = std::move(nf);
    }
  }
}

}  // namespace

raw::Mesh readMesh(Walker& w, const Chunk& mc) {
  raw::Mesh m;
  w.walk(mc.payload(), mc.end, [&](const Chunk& c) {
    Cursor cur = w.payload(c);
    switch (c.id) {
      case POINT_ARRAY: {
        uint16_t n = 0;
        bool ok = false;
        const size_t k = checkedCount(cur, 12, n, ok);
        if (!ok)
          w.error(c.start, "point count " + std::to_string(n) + " needs " + std::to_string(size_t{n} * 12) +
                               " bytes, chunk holds " + std::to_string(cur.left()) + "; read " +
                               std::to_string(k));
        cur.array(m.points, k);
        break;
      }
      case POINT_FLAG_ARRAY: {
        uint16_t n = 0;
        bool ok = false;
        const size_t k = checkedCount(cur, 2, n, ok);
        if (!ok)
          w.error(c.start, "point flag count " + std::to_string(n) + " exceeds the bytes present; read " +
                               std::to_string(k));
        cur.array(m.point_flags, k);
        break;
      }
      case TEX_VERTS: {
        uint16_t n = 0;
        bool ok = false;
        const size_t k = checkedCount(cur, 8, n, ok);
        if (!ok)
          w.error(c.start,
                  "UV count " + std::to_string(n) + " exceeds the bytes present; read " + std::to_string(k));
        cur.array(m.uvs, k);
        break;
      }
      case FACE_ARRAY:
        faceArray(w, c, m);
        break;
      case MESH_MATRIX: {
        std::array<float, 12> mat{};
        bool ok = true;
        for (auto& x : mat) ok = ok && cur.f32(x);
        if (ok)
          m.matrix = mat;
        else
          w.shortPayload(c, 48);
        break;
      }
      case MESH_COLOR:
        if (auto v = w.leaf<uint8_t>(c)) m.color = *v;
        break;
      default:
        break;
    }
  });
  finishMesh(w, mc, m);
  return m;
}

}  // namespace p3ds::read3ds_detail
