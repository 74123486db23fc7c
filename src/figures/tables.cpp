// Figure 3 tables. Values printed are the canonical material's (model/material.h): what the
// tracer rendered, not what a scene file said before defaults were applied.
#include "figures/tables.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/html_text.h"
#include "model/shading.h"

namespace p3ds::figures {

namespace {

// printf-style formatting of one number; the formats are literals at every call site.
template <size_t N>
std::string fmt(const char (&f)[N], double v) {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
#pragma GCC diagnostic pop
  return buf;
}

// "(0.10, 0.55, 0.10) = 26/140/26": the 0–1 value and the 8-bit swatch 3ds Max shows.
std::string colour(glm::vec3 c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f) = %d/%d/%d", static_cast<double>(c.x),
                static_cast<double>(c.y), static_cast<double>(c.z),
                static_cast<int>(std::lround(c.x * 255.0f)), static_cast<int>(std::lround(c.y * 255.0f)),
                static_cast<int>(std::lround(c.z * 255.0f)));
  return buf;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

std::string mdEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::vector<std::string> tableHeader() {
  return {"Material",          "Shader",         "Ambient",    "Diffuse",    "Diffuse map",
          "Specular",          "Specular Level", "Glossiness", "Exponent n", "Soften",
          "Self-Illumination", "Opacity",        "Used in"};
}

std::vector<std::string> tableCells(const MaterialRow& row) {
  const Material& m = row.material;
  std::string map = "none";
  if (const auto& d = m.map(MapChannel::Diffuse))
    map = d->file + ", amount " + fmt("%.0f %%", static_cast<double>(d->amount) * 100.0);
  return {m.name,
          m.shader == Shader::Phong ? "Phong" : "Blinn",
          colour(m.ambient),
          colour(m.diffuse),
          map,
          colour(m.specular),
          fmt("%.0f %%", static_cast<double>(m.specular_level) * 100.0),
          fmt("%.0f", static_cast<double>(m.glossiness) * 100.0),
          fmt("%.4g", specularExponent(m)),
          fmt("%.2f", static_cast<double>(m.soften)),
          fmt("%.0f %%", static_cast<double>(m.self_illum) * 100.0),
          fmt("%.0f %%", static_cast<double>(m.opacity) * 100.0),
          join(row.used_in, "; ")};
}

std::vector<MaterialRow> mergeRows(const std::vector<MaterialRow>& rows) {
  std::vector<MaterialRow> out;
  for (const auto& r : rows) {
    const auto cells = tableCells({r.material, {}});
    bool merged = false;
    for (auto& o : out) {
      if (tableCells({o.material, {}}) == cells) {
        o.used_in.insert(o.used_in.end(), r.used_in.begin(), r.used_in.end());
        merged = true;
        break;
      }
    }
    if (!merged) out.push_back(r);
  }
  return out;
}

std::string materialTableMarkdown(const std::vector<MaterialRow>& rows, const std::string& caption) {
  std::ostringstream s;
  s << "# Figure 3 — the Phong material parameters\n\n" << caption << "\n\n";
  const auto h = tableHeader();
  s << "|";
  for (const auto& c : h) s << ' ' << c << " |";
  s << "\n|";
  for (size_t i = 0; i < h.size(); ++i) s << "---|";
  s << "\n";
  for (const auto& r : rows) {
    s << "|";
    for (const auto& c : tableCells(r)) s << ' ' << mdEscape(c) << " |";
    s << "\n";
  }
  s << "\nColours: display-space values 0–1 and the 8-bit swatch 0–255. Exponent n = 2^(glossiness/10) "
       "(3ds Max Phong). Specular Level is a linear factor outside the power; Soften multiplies R·V by "
       "s(N·L/soften), s(r) = r(2 − r), where N·L < soften.\n";
  return s.str();
}

std::string materialTableHtmlFragment(const std::vector<MaterialRow>& rows) {
  std::ostringstream s;
  s << "<table class=\"params\">\n<thead><tr>";
  for (const auto& c : tableHeader()) s << "<th>" << htmlEscape(c) << "</th>";
  s << "</tr></thead>\n<tbody>\n";
  for (const auto& r : rows) {
    s << "<tr>";
    for (const auto& c : tableCells(r)) s << "<td>" << htmlEscape(c) << "</td>";
    s << "</tr>\n";
  }
  s << "</tbody>\n</table>\n";
  return s.str();
}

std::string materialTableHtml(const std::vector<MaterialRow>& rows, const std::string& caption) {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>Figure 3 — the Phong material parameters</title>\n"
    << "<style>body{font-family:'DejaVu Sans',Arial,sans-serif;margin:1.5em}"
       "table{border-collapse:collapse;font-size:13px}th,td{border:1px solid #999;padding:3px 6px;"
       "text-align:left;vertical-align:top}th{background:#eee}</style>\n</head>\n<body>\n"
    << "<h1>Figure 3 — the Phong material parameters</h1>\n<p>" << htmlEscape(caption) << "</p>\n"
    << materialTableHtmlFragment(rows)
    << "<p>Colours: display-space values 0–1 and the 8-bit swatch 0–255. Exponent n = "
       "2<sup>glossiness/10</sup> "
       "(3ds Max Phong).</p>\n</body>\n</html>\n";
  return s.str();
}

}  // namespace p3ds::figures
