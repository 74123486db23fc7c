#pragma once
// Figure 3: the 3ds Max Phong parameter panel, reproduced as the table of the parameters of
// every material the figures render, in the panel's units (colours 0–255 as the colour
// swatches show them and 0–1; Specular Level and map amounts in %, Glossiness 0–100, Soften
// 0–1) plus the exponent n the glossiness gives (model/shading.h). HTML and Markdown.
#include <string>
#include <vector>

#include "model/material.h"

namespace p3ds::figures {

struct MaterialRow {
  Material material;                 // as the scene reader produced it (name included)
  std::vector<std::string> used_in;  // panels, e.g. "fig5: Specular Level 200 %"
};

// Merges rows whose materials are identical in every tabulated field (same name and values),
// concatenating their used_in lists; keeps first-seen order.
std::vector<MaterialRow> mergeRows(const std::vector<MaterialRow>& rows);

// Column headers and the cells of one row, as plain text (shared by both formats, tested).
std::vector<std::string> tableHeader();
std::vector<std::string> tableCells(const MaterialRow& row);

std::string materialTableMarkdown(const std::vector<MaterialRow>& rows, const std::string& caption);
// A complete HTML document (UTF-8, no external resources).
std::string materialTableHtml(const std::vector<MaterialRow>& rows, const std::string& caption);
// Just the <table> element (for index.html).
std::string materialTableHtmlFragment(const std::vector<MaterialRow>& rows);

}  // namespace p3ds::figures
