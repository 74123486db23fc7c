#pragma once
// index.html: every figure with its caption, by relative paths only, so the output folder can be
// moved, served or opened from disk. A small inline script checks, once the page has loaded,
// that every <img> loaded with the size the generator expected (data-expect-width/-height) and
// writes the verdict into <pre id="image-check"> ("images: N ok, M failed"), which the browser
// check (tests/browser/check_gallery.sh) reads from Chromium's --dump-dom.
#include <string>
#include <vector>

namespace p3ds::figures {

struct GalleryImage {
  std::string src;  // relative path, '/'-separated
  std::string alt;
  int width = 0, height = 0;  // natural size expected
  int display_width = 0;      // > 0: shown this wide (a thumbnail); else at natural size
};

struct GalleryLink {
  std::string href;  // relative
  std::string text;
};

struct GallerySection {
  std::string id;  // "fig5" (anchor)
  std::string title;
  std::string caption;  // plain text (escaped here)
  std::vector<GalleryImage> images;
  std::string html;                // extra trusted HTML (figure 3's table), may be empty
  std::vector<GalleryLink> links;  // panels, scene files, EXRs, ...
};

std::string galleryHtml(const std::vector<GallerySection>& sections, const std::string& intro);

}  // namespace p3ds::figures
