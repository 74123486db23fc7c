// gltf_make_fixtures DIR: writes the glTF test fixtures (fixtures.h) into DIR.
#include <cstdio>

#include "fixtures.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gltf_make_fixtures DIR\n");
    return 1;
  }
  p3ds::fixtures::writeFixtures(argv[1]);
  return 0;
}
