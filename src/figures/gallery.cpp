#include "figures/gallery.h"

#include <sstream>

#include "core/html_text.h"
#include "viewer/viewer.h"

namespace p3ds::figures {

namespace {

// Relative URL: percent-encode what is not safe in a path (spaces, '%', '#', '?', non-ASCII).
std::string urlPath(const std::string& p) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : p) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' || c == '.' ||
        c == '-' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

const char* kCheckScript = R"js(
<script>
// Image check: every <img> must have loaded at the size the generator expected.
window.addEventListener('load', function () {
  var ok = 0, bad = 0, lines = [];
  var imgs = document.querySelectorAll('img');
  for (var i = 0; i < imgs.length; i++) {
    var im = imgs[i];
    var src = im.getAttribute('src');
    var ew = parseInt(im.getAttribute('data-expect-width'), 10);
    var eh = parseInt(im.getAttribute('data-expect-height'), 10);
    if (!im.complete || im.naturalWidth === 0) { bad++; lines.push('BROKEN ' + src); continue; }
    if (im.naturalWidth !== ew || im.naturalHeight !== eh) {
      bad++;
      lines.push('SIZE ' + src + ' ' + im.naturalWidth + 'x' + im.naturalHeight + ' expected ' + ew + 'x' + eh);
      continue;
    }
    ok++;
    lines.push('OK ' + src + ' ' + im.naturalWidth + 'x' + im.naturalHeight);
  }
  lines.push('images: ' + ok + ' ok, ' + bad + ' failed');
  var pre = document.getElementById('image-check');
  pre.textContent = lines.join('\n');
  document.documentElement.setAttribute('data-image-check', bad === 0 ? 'pass' : 'fail');
});
</script>
)js";

}  // namespace

std::string galleryHtml(const std::vector<GallerySection>& sections, const std::string& intro) {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>Illumination models: Phong analysis — the figures, reproduced</title>\n"
    << "<style>\n"
       "body{font-family:'DejaVu Sans',Arial,sans-serif;margin:1.5em "
       "auto;max-width:1700px;color:#111;padding:0 1em}\n"
       "figure{margin:0.5em 0 1em 0}figure img{max-width:100%;height:auto;border:1px solid #ccc}\n"
       "figcaption{font-size:15px;max-width:70em;margin-top:0.4em}\n"
       "section{margin-bottom:2.5em}ul.links{font-size:13px;columns:3}\n"
       "table.params{border-collapse:collapse;font-size:12px}table.params th,table.params td"
       "{border:1px solid #999;padding:3px 6px;text-align:left;vertical-align:top}table.params "
       "th{background:#eee}\n"
       "#image-check{font-size:12px;color:#555}\n"
       "</style>\n</head>\n<body>\n"
    << "<h1>Illumination models: Phong analysis — the figures, reproduced</h1>\n"
    << "<p>" << htmlEscape(intro) << "</p>\n<nav><ul>\n";
  for (const auto& sec : sections)
    s << "<li><a href=\"#" << sec.id << "\">" << htmlEscape(sec.title) << "</a></li>\n";
  s << "</ul></nav>\n";
  for (const auto& sec : sections) {
    s << "<section id=\"" << sec.id << "\">\n<h2>" << htmlEscape(sec.title) << "</h2>\n<figure>\n";
    for (const auto& im : sec.images) {
      int w = im.width, h = im.height;
      if (im.display_width > 0 && im.width > 0) {
        w = im.display_width;
        h = static_cast<int>((static_cast<long long>(im.height) * w + im.width / 2) / im.width);
      }
      s << "<img src=\"" << urlPath(im.src) << "\" alt=\"" << htmlEscape(im.alt) << "\" width=\"" << w
        << "\" height=\"" << h << "\" data-expect-width=\"" << im.width << "\" data-expect-height=\""
        << im.height << "\">\n";
    }
    s << sec.html;
    s << "<figcaption>" << htmlEscape(sec.caption) << "</figcaption>\n</figure>\n";
    if (!sec.links.empty()) {
      s << "<ul class=\"links\">\n";
      for (const auto& l : sec.links)
        s << "<li><a href=\"" << urlPath(l.href) << "\">" << htmlEscape(l.text) << "</a></li>\n";
      s << "</ul>\n";
    }
    s << "</section>\n";
  }
  s << "<pre id=\"image-check\">image check did not run (JavaScript off?)</pre>\n" << kCheckScript;
  // The live panels' three.js and modules, once (viewer/viewer.h).
  for (const auto& sec : sections)
    if (sec.html.find("class=\"p3ds-live\"") != std::string::npos) {
      s << viewer::liveScripts();
      break;
    }
  s << "</body>\n</html>\n";
  return s.str();
}

}  // namespace p3ds::figures
