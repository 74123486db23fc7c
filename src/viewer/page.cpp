// The page: inline style, data blocks (view JSON, the model, every module and shader as
// base64) and the classic loader script that publishes them (assets/loader.js).
#include <array>
#include <sstream>

#include "core/html_text.h"
#include "viewer/viewer.h"

namespace p3ds::viewer {

namespace {

// The modules the page's import map offers, and the text assets.
constexpr std::array<std::string_view, 10> kModules = {
    "three/core",
    "three",
    "three/addons/controls/OrbitControls.js",
    "three/addons/loaders/GLTFLoader.js",
    "three/addons/utils/BufferGeometryUtils.js",
    "three/addons/utils/SkeletonUtils.js",
    "p3ds/phong.js",
    "p3ds/panel.js",
    "p3ds/viewer.js",
    "p3ds/gallery.js",
};
constexpr std::array<std::string_view, 2> kTextAssets = {"phong.vert", "phong.frag"};

std::string_view need(std::string_view name) {
  // Every name above is in the asset table (src/viewer/CMakeLists.txt); a missing one is a
  // build error, not a run-time condition.
  const auto a = asset(name);
  return a ? *a : std::string_view{};
}

}  // namespace

std::string base64(std::string_view bytes) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = static_cast<uint32_t>(static_cast<uint8_t>(bytes[i])) << 16 |
                       static_cast<uint32_t>(static_cast<uint8_t>(bytes[i + 1])) << 8 |
                       static_cast<uint8_t>(bytes[i + 2]);
    out += tbl[v >> 18];
    out += tbl[(v >> 12) & 63];
    out += tbl[(v >> 6) & 63];
    out += tbl[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const uint32_t v = static_cast<uint32_t>(static_cast<uint8_t>(bytes[i])) << 16 |
                       (two ? static_cast<uint32_t>(static_cast<uint8_t>(bytes[i + 1])) << 8 : 0u);
    out += tbl[v >> 18];
    out += tbl[(v >> 12) & 63];
    out += two ? tbl[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string scriptSafeJson(const nlohmann::json& j) {
  const std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string styleBlock() { return "<style>\n" + std::string(need("viewer.css")) + "</style>\n"; }

std::string moduleBlocks(std::string_view entry_module, const std::string& extra_data) {
  std::ostringstream s;
  s << extra_data;
  for (std::string_view m : kModules)
    s << "<script type=\"application/octet-stream\" data-module=\"" << m << "\">" << base64(need(m))
      << "</script>\n";
  for (std::string_view a : kTextAssets)
    s << "<script type=\"application/octet-stream\" data-asset=\"" << a << "\">" << base64(need(a))
      << "</script>\n";
  s << "<script data-entry=\"" << entry_module << "\">\n" << need("loader.js") << "</script>\n";
  return s.str();
}

std::string viewerPage(const ViewerModel& model, bool embed_model, const std::string& model_url) {
  std::ostringstream s;
  const std::string title = htmlEscape(model.title);
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<meta name=\"generator\" content=\"phong3ds view\">\n"
    << "<link rel=\"icon\" href=\"data:,\">\n"
    << "<title>" << title << " — phong3ds view</title>\n"
    << styleBlock() << "</head>\n<body class=\"p3ds-viewer\">\n"
    << "<div id=\"p3ds-app\" data-title=\"" << title << "\">loading…</div>\n";
  std::ostringstream data;
  data << "<script type=\"application/json\" id=\"p3ds-view\">" << scriptSafeJson(model.view)
       << "</script>\n";
  data << "<script type=\"application/octet-stream\" id=\"p3ds-model\" data-format=\""
       << (model.binary ? "glb" : "gltf") << "\"";
  if (embed_model) {
    data << ">"
         << base64(std::string_view(reinterpret_cast<const char*>(model.gltf.data()), model.gltf.size()));
  } else {
    data << " data-src=\"" << htmlEscape(model_url) << "\">";
  }
  data << "</script>\n";
  s << moduleBlocks("p3ds/viewer.js", data.str()) << "</body>\n</html>\n";
  return s.str();
}

}  // namespace p3ds::viewer
