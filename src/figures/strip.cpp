// Strip composition for figures 1, 4–9, and figure 8's stacked columns.
#include "figures/strip.h"

#include <algorithm>
#include <glm/common.hpp>

namespace p3ds::figures {

StripLayout layoutStrip(const std::vector<std::pair<int, int>>& sizes, const StripStyle& style) {
  StripLayout l;
  int x = style.margin;
  int row_h = 0;
  const int top = style.margin + style.title_height;
  for (const auto& [w, h] : sizes) {
    PanelRect r;
    r.x = x;
    r.y = top;
    r.width = std::max(w, 1);
    r.height = std::max(h, 1);
    row_h = std::max(row_h, r.height);
    l.panels.push_back(r);
    x += r.width + style.margin;
  }
  for (auto& r : l.panels) {
    r.caption_x = r.x + 4;
    // Baseline about two thirds down the caption band: room for descenders.
    r.caption_y = top + row_h + (style.caption_height * 2) / 3;
  }
  l.width = std::max(x, 2 * style.margin + 1);
  l.height = top + row_h + style.caption_height + style.margin / 2;
  l.title_x = style.margin + 4;
  l.title_y = style.margin + (style.title_height * 2) / 3;
  return l;
}

ImageF stackPanels(const std::vector<ImageF>& panels, int gap) {
  if (panels.empty()) return {};
  gap = std::max(gap, 0);
  int width = 0, height = -gap;
  for (const auto& p : panels) {
    width = std::max(width, p.width);
    height += std::max(p.height, 0) + gap;
  }
  ImageF out(width, height, glm::vec3(1.0f));
  int top = 0;
  for (const auto& p : panels) {
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x) out.set(x, top + y, p.at(x, y));
    top += std::max(p.height, 0) + gap;
  }
  return out;
}

std::string composeStrip(const std::vector<ImageF>& panels, const std::vector<std::string>& labels,
                         const std::string& title, ImageF& out, const StripStyle& style) {
  if (panels.size() != labels.size())
    return "strip: " + std::to_string(panels.size()) + " panels but " + std::to_string(labels.size()) +
           " labels";
  std::vector<std::pair<int, int>> sizes;
  for (const auto& p : panels) {
    if (p.empty()) return "strip: empty panel";
    sizes.emplace_back(p.width, p.height);
  }
  const StripLayout l = layoutStrip(sizes, style);
  out = ImageF(l.width, l.height, glm::vec3(1.0f));
  for (size_t i = 0; i < panels.size(); ++i) {
    const PanelRect& r = l.panels[i];
    for (int y = 0; y < panels[i].height; ++y)
      for (int x = 0; x < panels[i].width; ++x)
        out.set(r.x + x, r.y + y, glm::clamp(panels[i].at(x, y), glm::vec3(0.0f), glm::vec3(1.0f)));
  }
  const glm::vec3 ink(0.05f);
  if (!title.empty()) {
    if (auto e = drawText(out, l.title_x, l.title_y, title, style.title_font, ink); !e.empty()) return e;
  }
  for (size_t i = 0; i < labels.size(); ++i) {
    const PanelRect& r = l.panels[i];
    if (auto e = drawText(out, r.caption_x, r.caption_y, labels[i], style.caption_font, ink); !e.empty())
      return e;
  }
  return {};
}

}  // namespace p3ds::figures
