#pragma once
// JSON of the raw .3ds contents (reader/raw3ds.h), lossless: every field the file held appears,
// keyed by its chunk name. This is `extras.phong.source_3ds` in glTF output and the raw part of
// `phong3ds dump --json`.
//
// Material form (absent fields are left out; flags appear only when set, as true):
//   "MAT_NAME": "Green",
//   "MAT_DIFFUSE": {"COLOR_24": [25, 140, 25], "LIN_COLOR_24": [..], "COLOR_F": [..], "LIN_COLOR_F": [..]},
//   "MAT_SHIN2PCT": {"kind": "int", "value": 30}      (kind "float": value is the stored fraction),
//   "MAT_WIRESIZE": 1.0, "MAT_SHADING": 3, "MAT_TWO_SIDE": true,
//   "MAT_ACUBIC": {"shade": 0, "antialias": 0, "flags": 0, "map_size": 0, "nth_frame": 0},
//   "MAT_TEXMAP": {"INT_PERCENTAGE": 100 | "FLOAT_PERCENTAGE": 1.0, "MAT_MAPNAME": "CHECKER.PNG",
//                  "MAT_MAP_TILING": 0, "MAT_MAP_TILINGOLD": 0, "MAT_MAP_TEXBLUR": 0.07,
//                  "MAT_MAP_TEXBLUR_OLD": 0, "MAT_MAP_USCALE": 1, "MAT_MAP_VSCALE": 1,
//                  "MAT_MAP_UOFFSET": 0, "MAT_MAP_VOFFSET": 0, "MAT_MAP_ANG": 30 (degrees),
//                  "MAT_MAP_COL1": [r,g,b], "MAT_MAP_COL2", "MAT_MAP_RCOL", "MAT_MAP_GCOL",
//                  "MAT_MAP_BCOL", "MAT_BUMP_PERCENT": 77}
//   and likewise for the other maps and the masks under their chunk names (MAT_TEXMASK, ...).
// Strings (names are arbitrary bytes in a .3ds) are made valid UTF-8 by jsonText()
// (schema/json_text.h), so dump() never throws.
// Floats are written with the shortest decimal that reads back as the same float; non-finite
// floats (hostile files) as the strings "nan", "inf", "-inf" (JSON has no such numbers).
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "reader/raw3ds.h"
#include "schema/json_text.h"

namespace p3ds {

nlohmann::json rawColorToJson(const raw::ColorChunk& c);
nlohmann::json rawPercentToJson(const raw::Percent& p);
nlohmann::json rawMapToJson(const raw::MapBlock& m);
nlohmann::json rawMaterialToJson(const raw::Material& m);

// The inverse of rawMaterialToJson (for reading source_3ds back). Unknown keys and ill-typed
// values are an error: returns false and sets error to a one-line reason naming the key.
bool rawMaterialFromJson(const nlohmann::json& j, raw::Material& out, std::string& error);

// File summary: "root", "size", "M3D_VERSION", "MESH_VERSION", "MASTER_SCALE", "AMBIENT_LIGHT",
// "material_count", "objects" (name, flags by chunk name, and a mesh with counts — points,
// faces, uvs, point flags, smoothing, material groups with face counts, MESH_MATRIX,
// MESH_COLOR, MSH_BOXMAP —, or a light or camera with all its fields), "KFHDR", "KFDATA"
// (rawKeyframerToJson) and "writer".
nlohmann::json rawFileSummaryToJson(const raw::File& f);

// The keyframer as stored: "KFSEG" [first, last], "KFCURTIME", and "nodes", each with "tag"
// (chunk name), "offset", and the chunks present under their names: NODE_ID, NODE_HDR (name,
// flags1, flags2, parent), INSTANCE_NAME, PIVOT, BOUNDBOX, MORPH_SMOOTH, and each track
// (POS_TRACK_TAG …) as {flags, key_count (as claimed), keys: [{frame, flags, tension,
// continuity, bias, ease_to, ease_from (those present), value}]}.
nlohmann::json rawKeyframerToJson(const raw::Keyframer& k);

// Which program probably wrote the file, from KFHDR (docs/FORMAT_3DS.md): "3ds Max" for
// "MAXSCENE", the header name otherwise, or "unknown (...)" saying what is missing.
std::string writerHint(const raw::File& f);

}  // namespace p3ds
