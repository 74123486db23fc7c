#pragma once
// raw .3ds → canonical material: the colour-chunk precedence, the MAT_ENTRY → Material mapping
// (the field table of docs/FORMAT_3DS.md onto docs/MODEL.md §5) and the map helpers it uses.
// The only module that reads both reader/ (raw::) and model/ (canonical) types; the consumers
// of the canonical scene (tracer, gltf) never include it.
#include <cstdint>
#include <optional>

#include "model/material.h"
#include "reader/raw3ds.h"

namespace p3ds {

class Diagnostics;

// The colour of a colour chunk, as Autodesk's readers take it: a linear sub-chunk wins over a
// display one whatever their order, and within a kind the float one over the byte one (bytes
// / 255). nullopt when the chunk holds no colour sub-chunk.
std::optional<raw::RgbF> resolvedColor(const raw::ColorChunk& c);

// Every field of the MAT_ENTRY; anything lossy, odd or out of range is a warning in `diag`
// under "MAT_ENTRY[<name>]/<CHUNK>" with the material's file offset. Absent fields keep the
// 3ds Max defaults of model/material.h (specular level 0, glossiness 0.1 …), except soften,
// which is 0.6 when MAT_PHONGSOFT is present and 0 otherwise (3ds Max's rule for old files).
// The result always satisfies sanitizeMaterial's ranges.
Material mapMaterial(const raw::Material& raw, Diagnostics& diag);

// Which canonical channel each raw map slot fills. MAT_SHINMAP → SpecularLevel (3ds Max's own
// importer makes the 3DS "shininess" map modulate the specular level, not glossiness).
MapChannel channelForSlot(raw::MapSlot slot);

// MAT_MAP_TILING / MAT_MAP_TILINGOLD bits → Tiling: mirror (0x2) wins; else no-wrap (0x10)
// or decal (0x1) → Clamp; else Wrap.
Tiling tilingFromFlags(uint16_t flags);

}  // namespace p3ds
