// extras.phong ↔ Material (docs/GLTF.md §3, docs/SCENE.md). The key names are docs/GLTF.md §3's; the extra
// keys (k_mode, k, faceted, wire, exponent_override, invert, alpha_source, name) are
// documented in phong_json.h and docs/MODEL.md §6.
#include "schema/phong_json.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <initializer_list>

#include "core/diag.h"
#include "core/float_text.h"
#include "model/shading.h"
#include "schema/json_checks.h"
#include "schema/json_text.h"

namespace p3ds {
namespace {

using nlohmann::json;

// Shortest decimal that reads back as the same float (core/float_text.h); extras.phong holds
// numbers only, and a canonical material is finite (sanitizeMaterial), so a non-finite value —
// never reached — is written 0.
double shortest(float f) { return shortestDouble(f).value_or(0.0); }

json vec3Json(glm::vec3 v) { return json::array({shortest(v.x), shortest(v.y), shortest(v.z)}); }
json vec2Json(glm::vec2 v) { return json::array({shortest(v.x), shortest(v.y)}); }

const char* shaderName(Shader s) { return s == Shader::Blinn ? "blinn" : "phong"; }
const char* kModeName(KMode k) {
  switch (k) {
    case KMode::Soften:
      return "soften";
    case KMode::InsideConst:
      return "inside_const";
    case KMode::OutsideConst:
      return "outside_const";
  }
  return "soften";
}
const char* tilingName(Tiling t) {
  switch (t) {
    case Tiling::Wrap:
      return "wrap";
    case Tiling::Mirror:
      return "mirror";
    case Tiling::Clamp:
      return "clamp";
  }
  return "wrap";
}

class Reader : public JsonChecks {
 public:
  explicit Reader(Diagnostics& d) : JsonChecks(d) {}

  // A number as float: a finite double outside float's range becomes ±FLT_MAX-ish ±inf, which
  // sanitizeMaterial clamps with a warning.
  bool number(const json& v, const std::string& where, float& out) {
    if (!v.is_number()) {
      error(where, "expected a number, got " + typeName(v));
      return false;
    }
    out = static_cast<float>(v.get<double>());
    return true;
  }
  template <int N>
  bool vec(const json& v, const std::string& where, float (&out)[N]) {
    if (!v.is_array() || v.size() != N) {
      error(where, "expected an array of " + std::to_string(N) + " numbers, got " +
                       (v.is_array() ? "an array of " + std::to_string(v.size()) : typeName(v)));
      return false;
    }
    for (int i = 0; i < N; ++i) {
      if (!v[static_cast<size_t>(i)].is_number()) {
        error(join(where, std::to_string(i)),
              "expected a number, got " + typeName(v[static_cast<size_t>(i)]));
        return false;
      }
      out[i] = static_cast<float>(v[static_cast<size_t>(i)].get<double>());
    }
    return true;
  }
  bool vec3(const json& v, const std::string& where, glm::vec3& out) {
    float a[3];
    if (!vec<3>(v, where, a)) return false;
    out = {a[0], a[1], a[2]};
    return true;
  }
  bool vec2(const json& v, const std::string& where, glm::vec2& out) {
    float a[2];
    if (!vec<2>(v, where, a)) return false;
    out = {a[0], a[1]};
    return true;
  }
};

}  // namespace

json materialToJson(const Material& m) {
  json j = json::object();
  j["version"] = kPhongJsonVersion;
  // Names and file names are bytes from a .3ds: made valid UTF-8 (schema/json_text.h) so the
  // JSON can always be serialised.
  if (!m.name.empty()) j["name"] = jsonText(m.name);
  j["shader"] = shaderName(m.shader);
  j["ambient"] = vec3Json(m.ambient);
  j["diffuse"] = vec3Json(m.diffuse);
  j["specular"] = vec3Json(m.specular);
  j["specular_level"] = shortest(m.specular_level);
  j["glossiness"] = shortest(m.glossiness);
  // The exponent the shading uses (prepare(): ≥ 1); an override is marked so it reads back.
  const double n = specularExponent(m);
  j["exponent"] = std::isfinite(n) ? std::max(n, 1.0) : 1.0;
  if (m.exponent_override) {
    j["exponent"] = shortest(*m.exponent_override);
    j["exponent_override"] = true;
  }
  j["soften"] = shortest(m.soften);
  j["k_mode"] = kModeName(m.k_mode);
  j["k"] = shortest(m.k);
  j["self_illum"] = m.self_illum_color ? vec3Json(*m.self_illum_color) : json(shortest(m.self_illum));
  j["opacity"] = shortest(m.opacity);
  j["two_sided"] = m.two_sided;
  j["faceted"] = m.faceted;
  j["wire"] = m.wire;
  json maps = json::object();
  for (size_t i = 0; i < kMapChannelCount; ++i) {
    const auto& t = m.maps[i];
    if (!t) continue;
    json mj = json::object();
    mj["file"] = jsonText(t->file);
    mj["amount"] = shortest(t->amount);
    mj["uv_scale"] = vec2Json(t->uv_scale);
    mj["uv_offset"] = vec2Json(t->uv_offset);
    mj["uv_rotation_deg"] = shortest(t->uv_rotation_deg);
    mj["tiling"] = tilingName(t->tiling);
    mj["blur"] = shortest(t->blur);
    mj["invert"] = t->invert;
    mj["alpha_source"] = t->alpha_source;
    maps[mapChannelName(static_cast<MapChannel>(i))] = std::move(mj);
  }
  j["maps"] = std::move(maps);
  return j;
}

Material materialFromJson(const json& j, Diagnostics& diag, const std::string& where) {
  Material m;
  Reader r(diag);
  if (!r.object(j, where)) return m;
  r.allowOnly(j, where, {"version",   "name",           "shader",     "ambient",    "diffuse",
                         "specular",  "specular_level", "glossiness", "exponent",   "exponent_override",
                         "soften",    "k_mode",         "k",          "self_illum", "opacity",
                         "two_sided", "faceted",        "wire",       "maps",       "source_3ds"});
  auto key = [&](const char* k) { return Reader::join(where, k); };

  if (j.contains("version")) {
    const json& v = j["version"];
    if (!v.is_number_integer() && !v.is_number_unsigned()) {
      r.error(key("version"),
              "expected an integer, got " + (v.is_number() ? v.dump() : JsonChecks::typeName(v)));
    } else if (v.get<long long>() != kPhongJsonVersion) {
      r.error(key("version"), "unsupported extras.phong version " + v.dump() +
                                  " (this program reads version " + std::to_string(kPhongJsonVersion) + ")");
    }
  }
  if (j.contains("name")) r.string(j["name"], key("name"), m.name);
  if (j.contains("shader")) {
    std::string s;
    if (r.string(j["shader"], key("shader"), s)) {
      if (s == "phong")
        m.shader = Shader::Phong;
      else if (s == "blinn")
        m.shader = Shader::Blinn;
      else
        r.error(key("shader"), "unknown shader \"" + s + "\" (expected phong or blinn)");
    }
  }
  if (j.contains("ambient")) r.vec3(j["ambient"], key("ambient"), m.ambient);
  if (j.contains("diffuse")) r.vec3(j["diffuse"], key("diffuse"), m.diffuse);
  if (j.contains("specular")) r.vec3(j["specular"], key("specular"), m.specular);
  if (j.contains("specular_level")) r.number(j["specular_level"], key("specular_level"), m.specular_level);
  if (j.contains("glossiness")) r.number(j["glossiness"], key("glossiness"), m.glossiness);
  if (j.contains("soften")) r.number(j["soften"], key("soften"), m.soften);
  if (j.contains("k_mode")) {
    std::string s;
    if (r.string(j["k_mode"], key("k_mode"), s)) {
      if (s == "soften")
        m.k_mode = KMode::Soften;
      else if (s == "inside_const")
        m.k_mode = KMode::InsideConst;
      else if (s == "outside_const")
        m.k_mode = KMode::OutsideConst;
      else
        r.error(key("k_mode"),
                "unknown k_mode \"" + s + "\" (expected soften, inside_const or outside_const)");
    }
  }
  if (j.contains("k")) r.number(j["k"], key("k"), m.k);
  if (j.contains("self_illum")) {
    const json& v = j["self_illum"];
    if (v.is_array()) {
      glm::vec3 c;
      if (r.vec3(v, key("self_illum"), c)) m.self_illum_color = c;
    } else if (v.is_number()) {
      r.number(v, key("self_illum"), m.self_illum);
    } else {
      r.error(key("self_illum"),
              "expected a number (mono) or an array of 3 numbers (colour), got " + JsonChecks::typeName(v));
    }
  }
  if (j.contains("opacity")) r.number(j["opacity"], key("opacity"), m.opacity);
  if (j.contains("two_sided")) r.boolean(j["two_sided"], key("two_sided"), m.two_sided);
  if (j.contains("faceted")) r.boolean(j["faceted"], key("faceted"), m.faceted);
  if (j.contains("wire")) r.boolean(j["wire"], key("wire"), m.wire);

  // Exponent: written for information; an override when marked, or when it disagrees with the
  // exponent the glossiness gives (a scene that sets n directly, e.g. figure 2).
  bool forced = false;
  if (j.contains("exponent_override")) r.boolean(j["exponent_override"], key("exponent_override"), forced);
  if (j.contains("exponent")) {
    float n = 0.0f;
    if (r.number(j["exponent"], key("exponent"), n)) {
      const double derived = specularExponent(m.shader, m.glossiness);
      if (forced || std::abs(static_cast<double>(n) - derived) > 1e-5 * derived) m.exponent_override = n;
    }
  } else if (forced) {
    r.error(key("exponent_override"), "exponent_override is true but no exponent is given");
  }

  if (j.contains("maps")) {
    const json& maps = j["maps"];
    const std::string mw = key("maps");
    if (r.object(maps, mw)) {
      for (auto it = maps.begin(); it != maps.end(); ++it) {
        const std::string cw = Reader::join(mw, it.key());
        int channel = -1;
        for (size_t c = 0; c < kMapChannelCount; ++c)
          if (it.key() == mapChannelName(static_cast<MapChannel>(c))) channel = static_cast<int>(c);
        if (channel < 0) {
          r.error(
              cw,
              "unknown map channel (expected diffuse, specular, specular_level, glossiness, opacity, bump, "
              "self_illum, reflection or texture2)");
          continue;
        }
        const json& mj = it.value();
        if (!r.object(mj, cw)) continue;
        r.allowOnly(mj, cw,
                    {"file", "amount", "uv_scale", "uv_offset", "uv_rotation_deg", "tiling", "blur", "invert",
                     "alpha_source"});
        TextureMap t;
        auto mk = [&](const char* k) { return Reader::join(cw, k); };
        if (!mj.contains("file")) {
          r.error(mk("file"), "a map needs a file");
        } else if (r.string(mj["file"], mk("file"), t.file) && t.file.empty()) {
          r.error(mk("file"), "empty file name");
        }
        if (mj.contains("amount")) r.number(mj["amount"], mk("amount"), t.amount);
        if (mj.contains("uv_scale")) r.vec2(mj["uv_scale"], mk("uv_scale"), t.uv_scale);
        if (mj.contains("uv_offset")) r.vec2(mj["uv_offset"], mk("uv_offset"), t.uv_offset);
        if (mj.contains("uv_rotation_deg"))
          r.number(mj["uv_rotation_deg"], mk("uv_rotation_deg"), t.uv_rotation_deg);
        if (mj.contains("tiling")) {
          std::string s;
          if (r.string(mj["tiling"], mk("tiling"), s)) {
            if (s == "wrap")
              t.tiling = Tiling::Wrap;
            else if (s == "mirror")
              t.tiling = Tiling::Mirror;
            else if (s == "clamp")
              t.tiling = Tiling::Clamp;
            else
              r.error(mk("tiling"), "unknown tiling \"" + s + "\" (expected wrap, mirror or clamp)");
          }
        }
        if (mj.contains("blur")) r.number(mj["blur"], mk("blur"), t.blur);
        if (mj.contains("invert")) r.boolean(mj["invert"], mk("invert"), t.invert);
        if (mj.contains("alpha_source")) r.boolean(mj["alpha_source"], mk("alpha_source"), t.alpha_source);
        m.maps[static_cast<size_t>(channel)] = std::move(t);
      }
    }
  }
  // Ranges: clamp with warnings under the same key paths (sanitizeMaterial joins with '/',
  // so give it the JSON path and let it name the key).
  Diagnostics local(diag.file());
  m = sanitizeMaterial(m, local, "");
  for (const Diagnostic& d : local.items()) {
    std::string path = d.where;
    for (char& ch : path)
      if (ch == '/') ch = '.';
    diag.add(d.severity, d.offset, Reader::join(where, path), d.message);
  }
  return m;
}

}  // namespace p3ds
