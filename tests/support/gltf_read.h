#pragma once
// A minimal glTF reader for the tests, independent of tinygltf and of the writer: JSON via
// nlohmann, GLB chunks by hand, accessors decoded from the buffer.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace p3ds::testgltf {

inline std::vector<uint8_t> slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + p.string());
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), {});
}

struct Gltf {
  nlohmann::json doc;
  std::vector<uint8_t> bin;

  // Floats of an accessor (VEC2/VEC3/SCALAR float), or indices as floats.
  std::vector<double> accessor(int index) const {
    const auto& a = doc["accessors"][static_cast<size_t>(index)];
    const auto& v = doc["bufferViews"][a["bufferView"].get<size_t>()];
    size_t off = v.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
    size_t comps = a["type"] == "VEC3" ? 3 : a["type"] == "VEC2" ? 2 : a["type"] == "VEC4" ? 4 : 1;
    size_t n = a["count"].get<size_t>() * comps;
    int ct = a["componentType"].get<int>();
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) {
      if (ct == 5126) {
        float f;
        std::memcpy(&f, &bin.at(off + i * 4), 4);
        out[i] = f;
      } else if (ct == 5123) {
        uint16_t u;
        std::memcpy(&u, &bin.at(off + i * 2), 2);
        out[i] = u;
      } else if (ct == 5125) {
        uint32_t u;
        std::memcpy(&u, &bin.at(off + i * 4), 4);
        out[i] = u;
      } else {
        throw std::runtime_error("component type");
      }
    }
    return out;
  }
};

inline Gltf load(const std::filesystem::path& p) {
  Gltf g;
  std::vector<uint8_t> b = slurp(p);
  if (b.size() >= 12 && std::memcmp(b.data(), "glTF", 4) == 0) {
    uint32_t jlen;
    std::memcpy(&jlen, &b[12], 4);
    g.doc = nlohmann::json::parse(b.begin() + 20, b.begin() + 20 + jlen);
    size_t o = 20 + jlen;
    if (o + 8 <= b.size()) {
      uint32_t blen;
      std::memcpy(&blen, &b[o], 4);
      g.bin.assign(b.begin() + static_cast<long>(o) + 8, b.begin() + static_cast<long>(o + 8 + blen));
    }
  } else {
    g.doc = nlohmann::json::parse(b);
    if (g.doc.contains("buffers"))
      g.bin = slurp(p.parent_path() / g.doc["buffers"][0]["uri"].get<std::string>());
  }
  return g;
}

}  // namespace p3ds::testgltf
