#pragma once
// The .3ds / .mli reader: a bounds-checked chunk walk over bytes in memory.
//
// Contract:
//  - Never reads out of bounds, never hangs, never crashes, whatever the bytes.
//  - A chunk is {uint16 id, uint32 length}; 6 <= length <= bytes left in the parent, else:
//    length < 6 ends the parent (error diagnostic), length too long is clamped (warning).
//    The walk always continues from start + length; trailing bytes after the root are ignored.
//  - Every count is checked against the bytes present before anything is allocated.
//  - Unknown chunks are skipped by their length. Repeated chunks: the last one wins.
//  - Only what ReadOptions asks for is decoded; the rest is skipped by length.
//  - Diagnostics name the file, byte offset and chunk path.
// ok is false only when the input is not a 3DS/MLI file at all (empty, too short, wrong root);
// a damaged but recognisable file gives ok = true with error diagnostics and what was read.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/diag.h"
#include "reader/raw3ds.h"

namespace p3ds {

struct ReadOptions {
  bool materials = true;    // MAT_ENTRY
  bool meshes = true;       // N_TRI_OBJECT contents (points, faces, groups, UVs, matrix)
  bool lights = true;       // N_DIRECT_LIGHT
  bool cameras = true;      // N_CAMERA
  bool keyframer = true;    // KFDATA: KFHDR, KFSEG, KFCURTIME and every node with its tracks
  unsigned max_depth = 32;  // chunk nesting deeper than this is skipped with a diagnostic

  static ReadOptions materialsOnly() {
    ReadOptions o;
    o.meshes = o.lights = o.cameras = o.keyframer = false;
    return o;
  }
};

struct ReadResult {
  raw::File file;
  Diagnostics diagnostics;
  bool ok = false;  // false: not a 3DS/MLI file (diagnostics say why)
};

ReadResult read3ds(std::span<const uint8_t> bytes, const std::string& filename,
                   const ReadOptions& options = {});
// Reads the file from disk first; an unreadable file gives ok = false with one error.
ReadResult read3dsFile(const std::filesystem::path& path, const ReadOptions& options = {});

// Chunk names ("MAT_DIFFUSE") for diagnostics and dumps; "0xABCD" for unknown ids.
std::string chunkName(uint16_t id);

}  // namespace p3ds
