#pragma once
// Writing a render: the image (PNG or EXR by extension, atomically) with its metadata, and
// optionally the ambient, diffuse and specular term images (figure 1 is made of them).
#include <filesystem>
#include <string>
#include <vector>

#include "image/image.h"
#include "tracer/render.h"

namespace p3ds {

// "phong3ds:spp", "phong3ds:seed", "phong3ds:render_seconds", "phong3ds:threads",
// "phong3ds:version", "Software" (PNG tEXt keywords / EXR string attributes).
ImageMetadata renderMetadata(const Scene& scene, const RenderOptions& options, const RenderStats& stats);

// Term image paths: PREFIX_ambient.EXT, PREFIX_diffuse.EXT, PREFIX_specular.EXT.
std::vector<std::filesystem::path> termPaths(const std::string& prefix, const std::string& ext);

// Writes out (and, with a non-empty terms_prefix, the three term images in the format of
// `out`'s extension; RenderOptions::terms must have been set). Returns "" or a one-line reason
// naming the file that could not be written.
std::string writeRender(const std::filesystem::path& out, const RenderResult& result,
                        const ImageMetadata& meta, const std::vector<std::filesystem::path>& inputs,
                        const std::string& terms_prefix = {});

}  // namespace p3ds
