#pragma once
// A labelled strip: a figure's panels side by side on a white page, a title above and each
// panel's caption under it. The layout is pure arithmetic (layoutStrip, tested on its own);
// composeStrip blits the panels and draws the text with OpenImageIO's text renderer through
// image/'s plugin (image/image.h drawText) — no font rasteriser of ours. Keep drawn text ASCII:
// Debian 12's OpenImageIO draws an em dash as a missing-glyph box.
#include <string>
#include <vector>

#include "image/image.h"

namespace p3ds::figures {

struct StripStyle {
  int margin = 12;          // page margin and gap between panels, px
  int title_height = 34;    // band above the panels
  int caption_height = 30;  // band under the panels
  int title_font = 18;      // px
  int caption_font = 14;    // px
};

struct PanelRect {
  int x = 0, y = 0, width = 0, height = 0;  // where the panel's pixels go
  int caption_x = 0, caption_y = 0;         // caption baseline-left
};

struct StripLayout {
  int width = 0, height = 0;
  int title_x = 0, title_y = 0;  // title baseline-left
  std::vector<PanelRect> panels;
};

// Panels are top-aligned in one row, in order; the row is as tall as the tallest panel.
// sizes: (width, height) of each panel, each ≥ 1.
StripLayout layoutStrip(const std::vector<std::pair<int, int>>& sizes, const StripStyle& style = {});

// Panels one above another, left-aligned on white with `gap` px between them (≥ 0), as wide as
// the widest: a column of figure 8 (the Phong render, the glTF render, the ΔE map). Values are
// copied as they are (composeStrip clamps). No panels: an empty image.
ImageF stackPanels(const std::vector<ImageF>& panels, int gap);

// The composed strip (display values; panel pixels clamped to [0,1]). labels.size() must equal
// panels.size(). Returns "" on success, else a one-line reason (e.g. the text plugin missing).
std::string composeStrip(const std::vector<ImageF>& panels, const std::vector<std::string>& labels,
                         const std::string& title, ImageF& out, const StripStyle& style = {});

}  // namespace p3ds::figures
