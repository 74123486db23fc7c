// p3ds-texconv FILE...: each image as PNG on stdout (protocol in texconv.h), through image.h
// convertToPng and so the OpenImageIO plugin. Spawned by 3ds2gltf, which cannot load OpenImageIO
// itself; not meant to be run by hand.
#include <cstdio>
#include <string>

#include "image/image.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: p3ds-texconv FILE... (PNG of each on stdout; used by 3ds2gltf)\n");
    return 1;
  }
  for (int i = 1; i < argc; ++i) {
    p3ds::PngConversion c;
    std::string e = p3ds::convertToPng(argv[i], c);
    if (!e.empty()) {
      for (char& ch : e)
        if (ch == '\n' || ch == '\r') ch = ' ';
      std::printf("error %s\n", e.c_str());
      continue;
    }
    std::printf("ok %zu %s\t%s\n", c.png.size(), c.format.c_str(), c.warning.c_str());
    if (std::fwrite(c.png.data(), 1, c.png.size(), stdout) != c.png.size()) return 1;
  }
  return std::fflush(stdout) == 0 ? 0 : 1;
}
