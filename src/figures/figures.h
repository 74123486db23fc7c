#pragma once
// `phong3ds figures -o DIR`: the paper's figures (catalog.h) rendered from their scene files.
//
// DIR receives (each file written whole or not at all, core/atomic_file.h):
//   index.html                     every figure with its caption (relative links only)
//   fig1.png fig4.png … fig7.png, fig9.png   labelled strips (panels + captions drawn by OpenImageIO)
//   fig8_fig5.png, fig8_fig6.png   figure 8: per panel of figures 5 and 6 a column of the Phong
//                                  render, the glTF BRDF's (figures/gltf_compare.h) and their ΔE00
//                                  map; each alone as fig8/<panel>_phong.png, _gltf.png, _delta.png
//                                  (their numbers in index.html's table)
//   fig9_error.png, fig9/<panel>_error.png   figure 9's error maps against the analytic sphere
//                                  (figures/shading_error.h; their numbers in index.html's table)
//   fig1/<panel>.png, fig1/<panel>.exr, fig4/…   each panel alone (EXR: float, before the clamp;
//                                  written for figure 1, whose panels must add up)
//   fig2.svg, fig2.png             the cos^n θ plot (PNG by rsvg-convert or headless Chromium)
//   fig3.html, fig3.md             the material parameter table
//   scenes/figN/*.json             the exact scene files rendered (so every pixel traces back)
//   scenes/fig4/checker.png        the generated checker texture figure 4 maps
// An existing DIR is reused; files the figures do not produce are left alone.
#include <filesystem>
#include <string>
#include <vector>

#include "core/diag.h"
#include "figures/catalog.h"
#include "figures/tables.h"
#include "image/image.h"
#include "scene/scene.h"

namespace p3ds::figures {

struct FiguresOptions {
  std::filesystem::path out_dir;
  std::filesystem::path scenes_dir;  // empty: the scene files compiled in; else read DIR/figN/*.json
  int threads = 0;                   // 0: all hardware threads
  int panel_size = 0;                // > 0: longer image side of every panel, aspect kept (quick runs)
  int spp = 0;                       // > 0: samples per pixel of every panel
  std::vector<int> only;             // figure numbers to make; empty: all of them
  bool quiet = false;
};

struct FiguresStats {
  int panels = 0;
  long long samples = 0;      // camera samples traced
  double render_seconds = 0;  // wall time inside the tracer
  double total_seconds = 0;
  int files_written = 0;
  std::string rasterizer;  // what rasterised fig2.svg ("" when not done)
};

// Runs everything; returns an ExitCode (core/diag.h). Problems go to diag (an error for each
// failure, warnings e.g. when no SVG renderer exists and fig2.png is skipped).
int runFigures(const FiguresOptions& opt, FiguresStats& stats, Diagnostics& diag);

// ---- pieces, for tests --------------------------------------------------------------------

// The text of a panel's scene file: from scenes_dir when non-empty, else embedded.
bool panelSceneText(const PanelDef& panel, const std::filesystem::path& scenes_dir, std::string& text,
                    Diagnostics& diag);

// Parses a panel's scene; relative file names (figure 4's checker.png) resolve in base_dir.
bool loadPanelScene(const PanelDef& panel, const std::filesystem::path& scenes_dir,
                    const std::filesystem::path& base_dir, Scene& scene, Diagnostics& diag);

// Quick-render overrides: longer side `size` (aspect kept, ≥ 1) and `spp`, each when > 0.
void overrideImage(Scene& scene, int size, int spp);

struct PanelImages {
  ImageF total;                       // the scene's selected terms summed, unclamped
  ImageF ambient, diffuse, specular;  // each term alone, unclamped (background 0)
  std::vector<float> coverage;        // per pixel, the fraction of samples that hit a surface
};

// Renders with the tracer (src/tracer). Returns "" on success.
std::string renderPanel(const Scene& scene, int threads, PanelImages& out);

// Writes the checker texture used by figure 4 into dir/checker.png. "" on success.
std::string writeChecker(const std::filesystem::path& dir);

// Figure 3's rows: the materials of every strip figure's panels, merged (tables.h mergeRows).
bool collectMaterialRows(const std::filesystem::path& scenes_dir, const std::filesystem::path& base_dir,
                         std::vector<MaterialRow>& rows, Diagnostics& diag);

// File stem of a panel's scene ("fig5/level_200.json" → "level_200").
std::string panelStem(const PanelDef& panel);

}  // namespace p3ds::figures
