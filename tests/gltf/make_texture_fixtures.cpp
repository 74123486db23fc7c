// gltf_make_texture_fixtures DIR: writes the asset tree of texture_fixtures.h into DIR (images
// through OpenImageIO), for the validator and three.js checks of converted textures.
#include <cstdio>
#include <string>

#include "texture_fixtures.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gltf_make_texture_fixtures DIR\n");
    return 1;
  }
  const std::string e = p3ds::fixtures::writeShipTree(argv[1]);
  if (!e.empty()) {
    std::fprintf(stderr, "gltf_make_texture_fixtures: %s\n", e.c_str());
    return 1;
  }
  return 0;
}
