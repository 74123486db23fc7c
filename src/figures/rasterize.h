#pragma once
// SVG → PNG through an external renderer, so that text and curves are drawn by a real library:
// `rsvg-convert` (Debian librsvg2-bin) when found on PATH, else headless Chromium (Debian
// `chromium`) with --screenshot. P3DS_SVG_RASTERIZER=rsvg-convert|chromium|none forces one
// (none: always fails, for tests of the fallback path).
//
// The PNG is written atomically (core/atomic_file.h). Nothing is written on failure.
#include <filesystem>
#include <string>

namespace p3ds::figures {

struct RasterizeResult {
  std::string error;  // "" on success
  std::string tool;   // "rsvg-convert" or "chromium" (what produced the PNG)
};

// Renders the SVG file `svg` at its own size (width × height px, needed by Chromium's window)
// into `png`. Relative references inside the SVG resolve against the SVG's folder.
RasterizeResult rasterizeSvg(const std::filesystem::path& svg, const std::filesystem::path& png, int width,
                             int height);

// First of rsvg-convert, chromium found on PATH (honouring P3DS_SVG_RASTERIZER), or "".
std::string availableSvgRasterizer();

// Looks a program up on PATH; "" when absent.
std::string findOnPath(const std::string& program);

}  // namespace p3ds::figures
