// See invariants.h. The bounds come from the chunk layouts of docs/FORMAT_3DS.md
// §1.2: a point is 12 bytes, a face 8, a UV 8, a point flag 2, a group entry 2.
#include "invariants.h"

namespace p3ds::fuzz {
namespace {

void bounded(std::vector<std::string>& out, const std::string& what, size_t count, size_t unit,
             size_t input) {
  if (count > 0 && count > input / unit)
    out.push_back(what + ": " + std::to_string(count) + " entries cannot come from " + std::to_string(input) +
                  " bytes");
}

void boundedString(std::vector<std::string>& out, const std::string& what, const std::string& s,
                   size_t input) {
  if (s.size() > input)
    out.push_back(what + ": string of " + std::to_string(s.size()) + " bytes from a " +
                  std::to_string(input) + "-byte input");
}

}  // namespace

std::vector<std::string> checkReadResult(const ReadResult& r, size_t input_size, const std::string& filename,
                                         bool materials_only) {
  std::vector<std::string> out;
  const raw::File& f = r.file;
  if (!r.ok && (!f.materials.empty() || !f.objects.empty()))
    out.push_back("ok == false but " + std::to_string(f.materials.size()) + " materials / " +
                  std::to_string(f.objects.size()) + " objects were returned");
  if (!r.ok && r.diagnostics.items().empty()) out.push_back("ok == false without a diagnostic saying why");
  for (const auto& d : r.diagnostics.items()) {
    if (d.message.empty()) out.push_back("a diagnostic without a message");
    if (d.file != filename)
      out.push_back("diagnostic names file '" + d.file + "', expected '" + filename + "'");
    if (d.offset && *d.offset > input_size)
      out.push_back("diagnostic offset " + std::to_string(*d.offset) + " past the input end");
    if (d.str().find('\n') != std::string::npos)
      out.push_back("a diagnostic spans several lines: " + d.str());
  }
  bounded(out, "materials", f.materials.size(), 6, input_size);
  bounded(out, "objects", f.objects.size(), 6, input_size);
  for (size_t mi = 0; mi < f.materials.size(); ++mi) {
    const auto& m = f.materials[mi];
    if (m.name) boundedString(out, "material name", *m.name, input_size);
    for (const auto* blocks : {&m.maps, &m.masks})
      for (const auto& b : *blocks)
        if (b && b->file) boundedString(out, "map file name", *b->file, input_size);
    if (m.offset >= input_size && input_size > 0) out.push_back("material offset past the input end");
  }
  for (size_t oi = 0; oi < f.objects.size(); ++oi) {
    const auto& o = f.objects[oi];
    const std::string where = "object " + std::to_string(oi) + " '" + o.name.substr(0, 40) + "'";
    boundedString(out, where + " name", o.name, input_size);
    if (materials_only && (o.light || o.camera))
      out.push_back(where + ": materialsOnly read a light or camera");
    if (!o.mesh) continue;
    const auto& m = *o.mesh;
    if (materials_only && (!m.points.empty() || !m.faces.empty() || !m.groups.empty() || !m.uvs.empty()))
      out.push_back(where + ": materialsOnly decoded mesh contents");
    bounded(out, where + " points", m.points.size(), 12, input_size);
    bounded(out, where + " point flags", m.point_flags.size(), 2, input_size);
    bounded(out, where + " uvs", m.uvs.size(), 8, input_size);
    bounded(out, where + " faces", m.faces.size(), 8, input_size);
    bounded(out, where + " smoothing", m.smoothing.size(), 4, input_size);
    if (!m.smoothing.empty() && m.smoothing.size() != m.faces.size())
      out.push_back(where + ": " + std::to_string(m.smoothing.size()) + " smoothing groups for " +
                    std::to_string(m.faces.size()) + " faces");
    const size_t np = m.points.size();
    for (size_t i = 0; i < m.faces.size(); ++i) {
      const auto& fc = m.faces[i];
      if (fc.a >= np || fc.b >= np || fc.c >= np) {
        out.push_back(where + ": face " + std::to_string(i) + " (" + std::to_string(fc.a) + "," +
                      std::to_string(fc.b) + "," + std::to_string(fc.c) + ") indexes past " +
                      std::to_string(np) + " points");
        break;
      }
    }
    size_t group_entries = 0;
    for (const auto& g : m.groups) {
      boundedString(out, where + " group name", g.material, input_size);
      group_entries += g.faces.size();
      for (uint16_t fi : g.faces)
        if (fi >= m.faces.size()) {
          out.push_back(where + ": group '" + g.material.substr(0, 40) + "' face " + std::to_string(fi) +
                        " >= " + std::to_string(m.faces.size()) + " faces");
          break;
        }
    }
    bounded(out, where + " group entries", group_entries, 2, input_size);
    for (const auto& s : m.boxmap) boundedString(out, where + " boxmap name", s, input_size);
  }
  if (materials_only && f.keyframer) out.push_back("materialsOnly read the keyframer header");
  if (f.keyframer) boundedString(out, "keyframer name", f.keyframer->name, input_size);
  return out;
}

std::vector<std::string> compareMaterials(const raw::File& full, const raw::File& only) {
  std::vector<std::string> out;
  if (full.materials.size() != only.materials.size()) {
    out.push_back("materialsOnly read " + std::to_string(only.materials.size()) + " materials, a full read " +
                  std::to_string(full.materials.size()));
    return out;
  }
  for (size_t i = 0; i < full.materials.size(); ++i) {
    const auto& a = full.materials[i];
    const auto& b = only.materials[i];
    if (a.name != b.name || a.offset != b.offset)
      out.push_back("material " + std::to_string(i) + " differs (name/offset)");
    for (size_t s = 0; s < raw::kMapSlotCount; ++s) {
      const auto& ma = a.maps[s];
      const auto& mb = b.maps[s];
      if (ma.has_value() != mb.has_value() || (ma && ma->file != mb->file))
        out.push_back("material " + std::to_string(i) + " map slot " + std::to_string(s) + " differs");
    }
  }
  return out;
}

}  // namespace p3ds::fuzz
