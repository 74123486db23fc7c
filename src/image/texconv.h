#pragma once
// Texture conversion for programs that do not load OpenImageIO (3ds2gltf is linked statically
// for start-up, and a static program cannot dlopen the OpenImageIO plugin: glibc's static dlopen
// crashes loading it). They spawn the small dynamically linked helper `p3ds-texconv` (built from
// texconv_main.cpp, which converts through image.h convertToPng and so the plugin) once per
// batch of files, only when a texture needs converting; a conversion without such a texture
// never starts it.
//
// The helper is looked for at $P3DS_TEXCONV (a file path; when set, the only place looked at),
// else next to the executable in ../lib/phong3ds/ (the installed layout, `cmake --install`), in
// its own folder, and in the build tree.
//
// Protocol (texconv_main.cpp writes it): `p3ds-texconv FILE...` writes, for each file in order,
// either "ok BYTES FORMAT\tWARNING\n" followed by BYTES bytes of PNG, or "error MESSAGE\n", on
// stdout, then exits 0.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace p3ds {

struct TexconvResult {
  bool ok = false;
  std::vector<uint8_t> png;  // the PNG, when ok
  std::string format;        // the source format, upper case ("TGA", "BMP", "GIF", "TIFF", ...)
  std::string warning;       // "" or one line (a GIF's later frames left out)
  std::string error;         // one line when !ok (also: the helper is missing or failed)
};

// One result per file, in order; one spawn of the helper for all of them (none for no files).
std::vector<TexconvResult> convertTexturesWithHelper(const std::vector<std::filesystem::path>& files);

// Where the helper is, or "" (then *why says where it was looked for).
std::filesystem::path texconvHelper(std::string* why = nullptr);

}  // namespace p3ds
