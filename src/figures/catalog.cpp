// The figure catalogue: the figures of "Illumination models: Phong analysis" (González
// Montaña, 2007; docs/MODEL.md §1), with our panel choices (docs/MODEL.md §14, samples/figures/*/*.json),
// figure 8, ours (the Phong law beside the glTF BRDF a viewer shades), and figure 9, drawn from
// the paper's conclusion (per-vertex against per-pixel lighting).
#include "figures/catalog.h"

#include <cstdio>
#include <utility>

namespace p3ds::figures {

namespace {

std::vector<FigureDef> build() {
  std::vector<FigureDef> out;
  {
    FigureDef f{1,
                "fig1",
                FigureKind::Strip,
                "Figure 1: the three terms and their sum",
                "Sphere and box with Phong materials: the ambient, diffuse and specular terms, and their "
                "sum I = A + D + S. Each panel renders the same scene with only the named terms summed "
                "(the scene's \"terms\"); the background is black so that the three term panels add up "
                "exactly to the last one.",
                {}};
    f.panels = {{"fig1/ambient.json", "Ambient only", 0},
                {"fig1/diffuse.json", "Diffuse only", 0},
                {"fig1/specular.json", "Specular only", 0},
                {"fig1/all.json", "Ambient + Diffuse + Specular", 0}};
    out.push_back(std::move(f));
  }
  out.push_back(
      {2,
       "fig2",
       FigureKind::Plot,
       "Figure 2: cos\u207F\u03B8",
       "cos^n(\u03B8) for \u03B8 from 0\u00B0 to 90\u00B0 and several exponents n: the bigger n, the "
       "narrower the curve, hence the smaller and sharper the highlight. n = 1, 2, 4, 8, 32, 128, "
       "1024 are 3ds Max's exponents n = 2^(glossiness/10) for glossiness 0, 10, 20, 30, 50, 70 "
       "and 100.",
       {}});
  out.push_back({3,
                 "fig3",
                 FigureKind::Table,
                 "Figure 3: the Phong material parameters",
                 "The 3ds Max Phong material parameter panel, reproduced as the table of the parameters of "
                 "every material these figures render: ambient, diffuse and specular colours, diffuse map "
                 "and its amount, Specular Level, Glossiness (with the exponent n it gives), Soften, "
                 "self-illumination and opacity.",
                 {}});
  {
    FigureDef f{4,
                "fig4",
                FigureKind::Strip,
                "Figure 4: diffuse components",
                "Several diffuse components: three diffuse colours, and a diffuse map (a checker the "
                "project generates) at amount 100 % and 50 % over the middle green. Specular Level is 0 % "
                "so that only the diffuse and ambient terms show (ambient locked to diffuse).",
                {}};
    f.panels = {{"fig4/dark_green.json", "Diffuse (0.05, 0.28, 0.05)", 0},
                {"fig4/mid_green.json", "Diffuse (0.10, 0.55, 0.10)", 0},
                {"fig4/light_green.json", "Diffuse (0.20, 0.85, 0.20)", 0},
                {"fig4/checker_100.json", "Checker map, amount 100 %", 100},
                {"fig4/checker_50.json", "Checker map, amount 50 %", 50}};
    out.push_back(std::move(f));
  }
  {
    FigureDef f{5,
                "fig5",
                FigureKind::Strip,
                "Figure 5: Specular Level",
                "Several Specular Level values (glossiness 30, soften 0.1). The level scales the highlight "
                "linearly; from 100 % on the peak saturates (clamped to white) and the saturated core "
                "widens (3ds Max's \"overloading\").",
                {}};
    for (int lv : {0, 25, 50, 100, 200, 500}) {
      char file[64], label[64];
      std::snprintf(file, sizeof file, "fig5/level_%03d.json", lv);
      std::snprintf(label, sizeof label, "Specular Level %d %%", lv);
      f.panels.push_back({file, label, static_cast<double>(lv)});
    }
    out.push_back(std::move(f));
  }
  {
    FigureDef f{6,
                "fig6",
                FigureKind::Strip,
                "Figure 6: Glossiness",
                "Several Glossiness values (Specular Level 100 %, soften 0.1): the bigger the glossiness, "
                "the smaller and sharper the highlight (n = 2^(glossiness/10) = 1, 2, 5.7, 32, 181, 1024); "
                "its peak stays the same.",
                {}};
    for (int g : {0, 10, 25, 50, 75, 100}) {
      char file[64], label[64];
      std::snprintf(file, sizeof file, "fig6/gloss_%03d.json", g);
      std::snprintf(label, sizeof label, "Glossiness %d", g);
      f.panels.push_back({file, label, static_cast<double>(g)});
    }
    out.push_back(std::move(f));
  }
  {
    FigureDef f{7,
                "fig7",
                FigureKind::Strip,
                "Figure 7: Soften",
                "Several Soften values (Specular Level 200 %, glossiness 10, key light about 110\u00B0 from "
                "the camera so that the terminator crosses the broad highlight): Soften smooths the "
                "gradient between the highlight and the rest of the surface, removing the hard edge "
                "where the highlight meets the terminator.",
                {}};
    const std::pair<int, const char*> v[] = {{0, "0.0"}, {10, "0.1"}, {30, "0.3"}, {60, "0.6"}, {100, "1.0"}};
    for (const auto& [pct, text] : v) {
      char file[64];
      std::snprintf(file, sizeof file, "fig7/soften_%03d.json", pct);
      f.panels.push_back({file, std::string("Soften ") + text, pct / 100.0});
    }
    out.push_back(std::move(f));
  }
  {
    // Figure 8's panels are figure 5's and figure 6's scene files, in their order.
    FigureDef f{8,
                "fig8",
                FigureKind::GltfBeside,
                "Figure 8: the Phong law beside the glTF BRDF",
                "Figure 5's and figure 6's materials (Specular Level, then Glossiness), one column per "
                "panel: on top 3ds Max's Phong law as in figures 5 and 6; in the middle the glTF 2.0 BRDF "
                "(Cook-Torrance: the GGX / Trowbridge-Reitz distribution, Smith visibility, Schlick "
                "Fresnel, KHR_materials_specular) on the factors 3ds2gltf writes for the material, shaded "
                "linearly and encoded to sRGB as a glTF viewer shows it without tone mapping; at the bottom "
                "the CIEDE2000 difference per pixel (black 0, white 20 or more, the scale of phong3ds "
                "compare). Same scene and camera; the glTF side's light and ambient as 3ds2gltf writes "
                "lights (3ds Max's values are display values: a viewer gets their sRGB decoding). Why they "
                "differ: the GGX distribution is "
                "normalised (its projected area integrates to 1), so its peak grows as 1/\u03B1\u00B2 as "
                "its lobe narrows, while Phong's cos^n lobe keeps the height level \u00D7 specular for "
                "every n; with roughness from the lobes' width alone (3ds2gltf --pbr formulas) the glTF "
                "highlight is a dim sheen at low glossiness and, at high glossiness, a spot brighter and "
                "wider than Phong's that clips to white; the fitted factors shown here (the default) trade "
                "roughness against F0 = 0.04 \u00D7 specularColor \u00D7 specularFactor, which "
                "KHR_materials_specular lets rise far above a dielectric's, to come closer, but a GGX lobe "
                "is not Phong's at any roughness. Phong's level scales the lobe without bound (the "
                "overloading of figure 5), while specularFactor stops at 1 and the Fresnel term rises "
                "towards F90 at grazing angles, where Phong's highlight does not change. And with no "
                "highlight at all (level 0) the two "
                "still differ: 3ds Max multiplies display values (ambient \u00D7 Ka + diffuse \u00D7 "
                "N\u00B7L), the viewer multiplies linear ones and encodes the sum, which lifts whatever is "
                "dim \u2014 the falloff towards the terminator and the side lit by the ambient alone: the "
                "floor no specular factor removes. The table gives each panel's factors, its mean, 95th "
                "percentile and largest \u0394E over the pixels wholly on the sphere, the mean over the "
                "highlight (where Phong's specular term exceeds 0.05), and the peak of the specular "
                "term alone on each side (display values; above 1 clips).",
                {}};
    for (const FigureDef& source : out)
      if (source.number == 5 || source.number == 6)
        f.panels.insert(f.panels.end(), source.panels.begin(), source.panels.end());
    out.push_back(std::move(f));
  }
  {
    FigureDef f{9,
                "fig9",
                FigureKind::Strip,
                "Figure 9: per-vertex and per-pixel lighting",
                "Per-vertex lighting (Gouraud: the law evaluated at the vertices and the colour "
                "interpolated across each triangle, as fixed-function OpenGL lit) beside per-pixel "
                "lighting, on UV spheres of 8 x 16, 16 x 32 and 64 x 128 facets (rings x segments), and "
                "the analytic sphere lit per pixel (first panel). Material of figure 6 at glossiness 50 "
                "(n = 32, Specular Level 100 %); shadows off. Per vertex, the highlight at the coarse "
                "tessellations is dimmed and displaced toward the vertex nearest its peak, and the "
                "facets show in the shading; per pixel, the same meshes come far closer (their normals are "
                "interpolated, their hit points lie on the facets) and differ most along their polygonal "
                "outline. The second row maps the difference from the "
                "analytic render (grey = 4 x the largest channel difference in display values; blue: "
                "pixels not fully covered by both, left out); the table gives the mean absolute "
                "difference and the highlight's peak: its value and its angle from the analytic peak.",
                {}};
    f.panels.push_back({"fig9/analytic.json", "Analytic sphere, per pixel", 0});
    for (const auto& [rings, segments] : {std::pair{8, 16}, std::pair{16, 32}, std::pair{64, 128}}) {
      char stem[64], label[64];
      std::snprintf(stem, sizeof stem, "fig9/uv%03dx%03d_", rings, segments);
      const double facets = static_cast<double>(rings) * segments;
      std::snprintf(label, sizeof label, "%dx%d per vertex", rings, segments);
      f.panels.push_back({std::string(stem) + "vertex.json", label, facets});
      std::snprintf(label, sizeof label, "%dx%d per pixel", rings, segments);
      f.panels.push_back({std::string(stem) + "pixel.json", label, facets});
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace

const std::vector<FigureDef>& figureCatalog() {
  static const std::vector<FigureDef> catalog = build();
  return catalog;
}

const FigureDef* findFigure(int number) {
  for (const auto& f : figureCatalog())
    if (f.number == number) return &f;
  return nullptr;
}

}  // namespace p3ds::figures
