// JSON of the raw .3ds contents, keyed by the chunk names of 3DSFTK.H / lib3ds
// (docs/FORMAT_3DS.md). One table per structure drives both directions, so
// toJson and fromJson cannot drift apart.
#include "schema/raw_json.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>

#include "core/float_text.h"
#include "reader/reader.h"

namespace p3ds {

using nlohmann::json;

namespace {

// Shortest decimal that reads back as the same float (core/float_text.h); a raw field keeps
// what the file held, so a non-finite float (a hostile file) is written as its name.
json jf(float f) {
  if (const std::optional<double> d = shortestDouble(f)) return *d;
  if (std::isnan(f)) return "nan";
  return f > 0 ? "inf" : "-inf";
}

bool getFloat(const json& j, float& out) {
  if (j.is_number()) {
    out = j.get<float>();
    return true;
  }
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "nan")
      out = std::nanf("");
    else if (s == "inf")
      out = INFINITY;
    else if (s == "-inf")
      out = -INFINITY;
    else
      return false;
    return true;
  }
  return false;
}

template <class Int>
bool getInt(const json& j, Int& out) {
  if (!j.is_number_integer()) return false;
  const auto v = j.get<int64_t>();
  if (v < std::numeric_limits<Int>::min() || v > std::numeric_limits<Int>::max()) return false;
  out = static_cast<Int>(v);
  return true;
}

json rgb8(const raw::Rgb8& c) { return json::array({c[0], c[1], c[2]}); }
json rgbf(const raw::RgbF& c) { return json::array({jf(c[0]), jf(c[1]), jf(c[2])}); }
bool getRgb8(const json& j, raw::Rgb8& c) {
  if (!j.is_array() || j.size() != 3) return false;
  for (size_t i = 0; i < 3; ++i)
    if (!getInt(j[i], c[i])) return false;
  return true;
}
bool getRgbf(const json& j, raw::RgbF& c) {
  if (!j.is_array() || j.size() != 3) return false;
  for (size_t i = 0; i < 3; ++i)
    if (!getFloat(j[i], c[i])) return false;
  return true;
}

bool colorFromJson(const json& j, raw::ColorChunk& c, std::string& err, const std::string& key) {
  if (!j.is_object()) return err = key + ": expected an object of colour sub-chunks", false;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    bool ok = false;
    if (k == "COLOR_F")
      ok = getRgbf(*it, c.color_f.emplace());
    else if (k == "LIN_COLOR_F")
      ok = getRgbf(*it, c.lin_color_f.emplace());
    else if (k == "COLOR_24")
      ok = getRgb8(*it, c.color_24.emplace());
    else if (k == "LIN_COLOR_24")
      ok = getRgb8(*it, c.lin_color_24.emplace());
    else
      return err = key + "." + k + ": unknown colour sub-chunk", false;
    if (!ok) return err = key + "." + k + ": expected 3 numbers", false;
  }
  return true;
}

bool percentFromJson(const json& j, raw::Percent& p, std::string& err, const std::string& key) {
  if (!j.is_object() || !j.contains("kind") || !j.contains("value") || j.size() != 2)
    return err = key + ": expected {\"kind\": \"int\"|\"float\", \"value\": number}", false;
  const json& kind = j["kind"];
  if (kind == "int") {
    p.kind = raw::Percent::Kind::Int;
    if (!getInt(j["value"], p.int_value)) return err = key + ".value: expected an int16", false;
  } else if (kind == "float") {
    p.kind = raw::Percent::Kind::Float;
    if (!getFloat(j["value"], p.float_value)) return err = key + ".value: expected a number", false;
  } else {
    return err = key + ".kind: expected \"int\" or \"float\"", false;
  }
  return true;
}

// Map block fields (chunk name, member).
struct MapFloat {
  const char* name;
  std::optional<float> raw::MapBlock::*field;
};
constexpr MapFloat kMapFloats[] = {
    {"MAT_MAP_TEXBLUR", &raw::MapBlock::blur},     {"MAT_MAP_TEXBLUR_OLD", &raw::MapBlock::blur_old},
    {"MAT_MAP_USCALE", &raw::MapBlock::u_scale},   {"MAT_MAP_VSCALE", &raw::MapBlock::v_scale},
    {"MAT_MAP_UOFFSET", &raw::MapBlock::u_offset}, {"MAT_MAP_VOFFSET", &raw::MapBlock::v_offset},
    {"MAT_MAP_ANG", &raw::MapBlock::rotation_deg},
};
struct MapRgb {
  const char* name;
  std::optional<raw::Rgb8> raw::MapBlock::*field;
};
constexpr MapRgb kMapRgbs[] = {
    {"MAT_MAP_COL1", &raw::MapBlock::col1}, {"MAT_MAP_COL2", &raw::MapBlock::col2},
    {"MAT_MAP_RCOL", &raw::MapBlock::rcol}, {"MAT_MAP_GCOL", &raw::MapBlock::gcol},
    {"MAT_MAP_BCOL", &raw::MapBlock::bcol},
};

struct MatColor {
  const char* name;
  std::optional<raw::ColorChunk> raw::Material::*field;
};
constexpr MatColor kMatColors[] = {{"MAT_AMBIENT", &raw::Material::ambient},
                                   {"MAT_DIFFUSE", &raw::Material::diffuse},
                                   {"MAT_SPECULAR", &raw::Material::specular}};
struct MatPercent {
  const char* name;
  std::optional<raw::Percent> raw::Material::*field;
};
constexpr MatPercent kMatPercents[] = {
    {"MAT_SHININESS", &raw::Material::shininess},   {"MAT_SHIN2PCT", &raw::Material::shin2pct},
    {"MAT_SHIN3PCT", &raw::Material::shin3pct},     {"MAT_TRANSPARENCY", &raw::Material::transparency},
    {"MAT_XPFALL", &raw::Material::xpfall},         {"MAT_REFBLUR", &raw::Material::refblur},
    {"MAT_SELF_ILPCT", &raw::Material::self_ilpct},
};
struct MatFlag {
  const char* name;
  bool raw::Material::*field;
};
constexpr MatFlag kMatFlags[] = {
    {"MAT_SELF_ILLUM", &raw::Material::self_illum},
    {"MAT_TWO_SIDE", &raw::Material::two_side},
    {"MAT_DECAL", &raw::Material::decal},
    {"MAT_ADDITIVE", &raw::Material::additive},
    {"MAT_WIRE", &raw::Material::wire},
    {"MAT_SUPERSMP", &raw::Material::supersample},
    {"MAT_FACEMAP", &raw::Material::facemap},
    {"MAT_XPFALLIN", &raw::Material::xpfallin},
    {"MAT_PHONGSOFT", &raw::Material::phongsoft},
    {"MAT_WIREABS", &raw::Material::wireabs},
    {"MAT_USE_XPFALL", &raw::Material::use_xpfall},
    {"MAT_USE_REFBLUR", &raw::Material::use_refblur},
};

bool mapFromJson(const json& j, raw::MapBlock& m, std::string& err, const std::string& key) {
  if (!j.is_object()) return err = key + ": expected an object of map sub-chunks", false;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const std::string at = key + "." + k;
    bool ok = true, known = true;
    if (k == "INT_PERCENTAGE") {
      raw::Percent p;
      ok = getInt(*it, p.int_value);
      m.amount = p;
    } else if (k == "FLOAT_PERCENTAGE") {
      raw::Percent p;
      p.kind = raw::Percent::Kind::Float;
      ok = getFloat(*it, p.float_value);
      m.amount = p;
    } else if (k == "MAT_MAPNAME") {
      ok = it->is_string();
      if (ok) m.file = it->get<std::string>();
    } else if (k == "MAT_MAP_TILING") {
      ok = getInt(*it, m.tiling.emplace());
    } else if (k == "MAT_MAP_TILINGOLD") {
      ok = getInt(*it, m.tiling_old.emplace());
    } else if (k == "MAT_BUMP_PERCENT") {
      ok = getInt(*it, m.bump_percent.emplace());
    } else {
      known = false;
      for (const auto& f : kMapFloats)
        if (k == f.name) known = true, ok = getFloat(*it, (m.*f.field).emplace());
      for (const auto& f : kMapRgbs)
        if (k == f.name) known = true, ok = getRgb8(*it, (m.*f.field).emplace());
    }
    if (!known) return err = at + ": unknown map sub-chunk", false;
    if (!ok) return err = at + ": ill-typed value", false;
  }
  return true;
}

}  // namespace

json rawColorToJson(const raw::ColorChunk& c) {
  json j = json::object();
  if (c.color_f) j["COLOR_F"] = rgbf(*c.color_f);
  if (c.color_24) j["COLOR_24"] = rgb8(*c.color_24);
  if (c.lin_color_24) j["LIN_COLOR_24"] = rgb8(*c.lin_color_24);
  if (c.lin_color_f) j["LIN_COLOR_F"] = rgbf(*c.lin_color_f);
  return j;
}

json rawPercentToJson(const raw::Percent& p) {
  if (p.kind == raw::Percent::Kind::Int) return {{"kind", "int"}, {"value", p.int_value}};
  return {{"kind", "float"}, {"value", jf(p.float_value)}};
}

json rawMapToJson(const raw::MapBlock& m) {
  json j = json::object();
  if (m.amount) {
    if (m.amount->kind == raw::Percent::Kind::Int)
      j["INT_PERCENTAGE"] = m.amount->int_value;
    else
      j["FLOAT_PERCENTAGE"] = jf(m.amount->float_value);
  }
  if (m.file) j["MAT_MAPNAME"] = jsonText(*m.file);
  if (m.tiling) j["MAT_MAP_TILING"] = *m.tiling;
  if (m.tiling_old) j["MAT_MAP_TILINGOLD"] = *m.tiling_old;
  for (const auto& f : kMapFloats)
    if (m.*f.field) j[f.name] = jf(*(m.*f.field));
  for (const auto& f : kMapRgbs)
    if (m.*f.field) j[f.name] = rgb8(*(m.*f.field));
  if (m.bump_percent) j["MAT_BUMP_PERCENT"] = *m.bump_percent;
  return j;
}

json rawMaterialToJson(const raw::Material& m) {
  json j = json::object();
  if (m.name) j["MAT_NAME"] = jsonText(*m.name);
  for (const auto& f : kMatColors)
    if (m.*f.field) j[f.name] = rawColorToJson(*(m.*f.field));
  for (const auto& f : kMatPercents)
    if (m.*f.field) j[f.name] = rawPercentToJson(*(m.*f.field));
  if (m.wire_size) j["MAT_WIRESIZE"] = jf(*m.wire_size);
  if (m.shading) j["MAT_SHADING"] = *m.shading;
  if (m.acubic)
    j["MAT_ACUBIC"] = {{"shade", m.acubic->shade},
                       {"antialias", m.acubic->antialias},
                       {"flags", m.acubic->flags},
                       {"map_size", m.acubic->map_size},
                       {"nth_frame", m.acubic->nth_frame}};
  for (const auto& f : kMatFlags)
    if (m.*f.field) j[f.name] = true;
  for (size_t i = 0; i < raw::kMapSlotCount; ++i) {
    if (m.maps[i]) j[chunkName(raw::kMapChunkIds[i])] = rawMapToJson(*m.maps[i]);
    if (m.masks[i]) j[chunkName(raw::kMaskChunkIds[i])] = rawMapToJson(*m.masks[i]);
  }
  return j;
}

bool rawMaterialFromJson(const json& j, raw::Material& out, std::string& err) {
  raw::Material m;
  if (!j.is_object()) return err = "source_3ds: expected an object", false;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    const json& v = *it;
    if (k == "MAT_NAME") {
      if (!v.is_string()) return err = k + ": expected a string", false;
      m.name = v.get<std::string>();
      continue;
    }
    if (k == "MAT_WIRESIZE") {
      if (!getFloat(v, m.wire_size.emplace())) return err = k + ": expected a number", false;
      continue;
    }
    if (k == "MAT_SHADING") {
      if (!getInt(v, m.shading.emplace())) return err = k + ": expected an int16", false;
      continue;
    }
    if (k == "MAT_ACUBIC") {
      raw::Acubic a;
      if (!v.is_object() || v.size() != 5 || !getInt(v.value("shade", json()), a.shade) ||
          !getInt(v.value("antialias", json()), a.antialias) || !getInt(v.value("flags", json()), a.flags) ||
          !getInt(v.value("map_size", json()), a.map_size) ||
          !getInt(v.value("nth_frame", json()), a.nth_frame))
        return err = k + ": expected {shade, antialias, flags, map_size, nth_frame} integers", false;
      m.acubic = a;
      continue;
    }
    bool done = false;
    for (const auto& f : kMatColors)
      if (k == f.name) {
        if (!colorFromJson(v, (m.*f.field).emplace(), err, k)) return false;
        done = true;
      }
    for (const auto& f : kMatPercents)
      if (k == f.name) {
        if (!percentFromJson(v, (m.*f.field).emplace(), err, k)) return false;
        done = true;
      }
    for (const auto& f : kMatFlags)
      if (k == f.name) {
        if (!v.is_boolean()) return err = k + ": expected true or false", false;
        m.*f.field = v.get<bool>();
        done = true;
      }
    for (size_t i = 0; i < raw::kMapSlotCount && !done; ++i) {
      for (int mask = 0; mask < 2; ++mask) {
        const uint16_t id = mask ? raw::kMaskChunkIds[i] : raw::kMapChunkIds[i];
        if (k != chunkName(id)) continue;
        raw::MapBlock b;
        b.chunk_id = id;
        if (!mapFromJson(v, b, err, k)) return false;
        (mask ? m.masks[i] : m.maps[i]) = b;
        done = true;
      }
    }
    if (!done) return err = k + ": unknown source_3ds key", false;
  }
  out = std::move(m);
  return true;
}

namespace {

json objectFlagsJson(uint32_t flags) {
  json a = json::array();
  for (uint16_t bit = 0; bit < 8; ++bit)
    if (flags & (1u << bit)) a.push_back(chunkName(static_cast<uint16_t>(chunk::OBJ_FLAGS_FIRST + bit)));
  return a;
}

json meshSummary(const raw::Mesh& m) {
  json j = {{"points", m.points.size()},
            {"faces", m.faces.size()},
            {"uvs", m.uvs.size()},
            {"point_flags", m.point_flags.size()},
            {"smoothing", m.smoothing.size()}};
  json groups = json::array();
  for (const auto& g : m.groups)
    groups.push_back({{"material", jsonText(g.material)}, {"faces", g.faces.size()}});
  j["groups"] = groups;
  if (m.matrix) {
    json a = json::array();
    for (float x : *m.matrix) a.push_back(jf(x));
    j["MESH_MATRIX"] = a;
  }
  if (m.color) j["MESH_COLOR"] = *m.color;
  if (!m.boxmap.empty()) {
    json a = json::array();
    for (const auto& s : m.boxmap) a.push_back(jsonText(s));
    j["MSH_BOXMAP"] = a;
  }
  return j;
}

json vec3(const glm::vec3& v) { return json::array({jf(v.x), jf(v.y), jf(v.z)}); }

json lightJson(const raw::Light& l) {
  json j = {{"position", vec3(l.position)}};
  if (l.color) j["color"] = rawColorToJson(*l.color);
  if (l.multiplier) j["DL_MULTIPLIER"] = jf(*l.multiplier);
  if (l.off) j["DL_OFF"] = true;
  if (l.attenuate) j["DL_ATTENUATE"] = true;
  if (l.attenuation_inner) j["DL_INNER_RANGE"] = jf(*l.attenuation_inner);
  if (l.attenuation_outer) j["DL_OUTER_RANGE"] = jf(*l.attenuation_outer);
  if (l.spot)
    j["DL_SPOTLIGHT"] = {{"target", vec3(l.spot->target)},
                         {"hotspot_deg", jf(l.spot->hotspot_deg)},
                         {"falloff_deg", jf(l.spot->falloff_deg)}};
  return j;
}

json cameraJson(const raw::Camera& c) {
  json j = {{"position", vec3(c.position)},
            {"target", vec3(c.target)},
            {"roll_deg", jf(c.roll_deg)},
            {"lens_mm", jf(c.lens_mm)}};
  if (c.near_range || c.far_range)
    j["CAM_RANGES"] = {jf(c.near_range.value_or(0.0f)), jf(c.far_range.value_or(0.0f))};
  return j;
}

json keyHeaderJson(const raw::KeyHeader& h) {
  json j = {{"frame", h.frame}};
  if (h.flags) j["flags"] = h.flags;
  if (h.tension) j["tension"] = jf(*h.tension);
  if (h.continuity) j["continuity"] = jf(*h.continuity);
  if (h.bias) j["bias"] = jf(*h.bias);
  if (h.ease_to) j["ease_to"] = jf(*h.ease_to);
  if (h.ease_from) j["ease_from"] = jf(*h.ease_from);
  return j;
}
json keyValueJson(const glm::vec3& v) { return vec3(v); }
json keyValueJson(float v) { return jf(v); }
json keyValueJson(const raw::RotationValue& v) { return {{"angle", jf(v.angle)}, {"axis", vec3(v.axis)}}; }
json keyValueJson(const std::string& v) { return jsonText(v); }
json keyValueJson(const raw::NoValue&) { return nullptr; }

template <class V>
json trackJson(const raw::Track<V>& t) {
  json keys = json::array();
  for (const raw::TrackKey<V>& k : t.keys) {
    json jk = keyHeaderJson(k.header);
    json v = keyValueJson(k.value);
    if (!v.is_null()) jk["value"] = std::move(v);
    keys.push_back(std::move(jk));
  }
  json j = {{"flags", t.flags}, {"key_count", t.key_count}, {"keys", std::move(keys)}};
  if (t.reserved[0] || t.reserved[1]) j["reserved"] = {t.reserved[0], t.reserved[1]};
  return j;
}

json keyframerNodeJson(const raw::KeyframerNode& n) {
  json j = {{"tag", chunkName(n.tag)}, {"offset", n.offset}};
  if (n.node_id) j["NODE_ID"] = *n.node_id;
  if (n.header) {
    j["NODE_HDR"] = {{"name", jsonText(n.header->name)},
                     {"flags1", n.header->flags1},
                     {"flags2", n.header->flags2},
                     {"parent", n.header->parent}};
  }
  if (n.instance_name) j["INSTANCE_NAME"] = jsonText(*n.instance_name);
  if (n.pivot) j["PIVOT"] = vec3(*n.pivot);
  if (n.bound_box) j["BOUNDBOX"] = {vec3((*n.bound_box)[0]), vec3((*n.bound_box)[1])};
  if (n.morph_smooth) j["MORPH_SMOOTH"] = jf(*n.morph_smooth);
  if (n.position) j["POS_TRACK_TAG"] = trackJson(*n.position);
  if (n.rotation) j["ROT_TRACK_TAG"] = trackJson(*n.rotation);
  if (n.scale) j["SCL_TRACK_TAG"] = trackJson(*n.scale);
  if (n.fov) j["FOV_TRACK_TAG"] = trackJson(*n.fov);
  if (n.roll) j["ROLL_TRACK_TAG"] = trackJson(*n.roll);
  if (n.color) j["COL_TRACK_TAG"] = trackJson(*n.color);
  if (n.morph) j["MORPH_TRACK_TAG"] = trackJson(*n.morph);
  if (n.hotspot) j["HOT_TRACK_TAG"] = trackJson(*n.hotspot);
  if (n.falloff) j["FALL_TRACK_TAG"] = trackJson(*n.falloff);
  if (n.hide) j["HIDE_TRACK_TAG"] = trackJson(*n.hide);
  return j;
}

}  // namespace

std::string writerHint(const raw::File& f) {
  if (!f.keyframer) return "unknown (no keyframer header)";
  const raw::KeyframerHeader& k = f.keyframer.value();
  if (k.name == "MAXSCENE") return "3ds Max";
  if (k.name.empty()) return "unknown (KFHDR revision " + std::to_string(k.revision) + " with an empty name)";
  return k.name;
}

json rawFileSummaryToJson(const raw::File& f) {
  json j = json::object();
  j["root"] = chunkName(f.root_id);
  j["size"] = f.size;
  if (f.m3d_version) j["M3D_VERSION"] = *f.m3d_version;
  if (f.mesh_version) j["MESH_VERSION"] = *f.mesh_version;
  if (f.master_scale) j["MASTER_SCALE"] = jf(*f.master_scale);
  if (f.ambient_light) j["AMBIENT_LIGHT"] = rawColorToJson(*f.ambient_light);
  j["material_count"] = f.materials.size();
  json objs = json::array();
  for (const auto& o : f.objects) {
    json jo = {{"name", jsonText(o.name)}};
    if (o.flags) jo["flags"] = objectFlagsJson(o.flags);
    if (o.mesh) jo["mesh"] = meshSummary(*o.mesh);
    if (o.light) jo["light"] = lightJson(*o.light);
    if (o.camera) jo["camera"] = cameraJson(*o.camera);
    objs.push_back(jo);
  }
  j["objects"] = objs;
  if (f.keyframer)
    j["KFHDR"] = {{"revision", f.keyframer->revision},
                  {"name", jsonText(f.keyframer->name)},
                  {"animation_length", f.keyframer->animation_length}};
  if (f.kfdata) j["KFDATA"] = rawKeyframerToJson(*f.kfdata);
  j["writer"] = jsonText(writerHint(f));
  return j;
}

json rawKeyframerToJson(const raw::Keyframer& k) {
  json j = json::object();
  if (k.segment) j["KFSEG"] = {(*k.segment)[0], (*k.segment)[1]};
  if (k.current_frame) j["KFCURTIME"] = *k.current_frame;
  json nodes = json::array();
  for (const raw::KeyframerNode& n : k.nodes) nodes.push_back(keyframerNodeJson(n));
  j["nodes"] = std::move(nodes);
  return j;
}

}  // namespace p3ds
