#pragma once
// extras.phong (docs/GLTF.md §3): the exact canonical Phong material as JSON, both ways.
// The same reader takes the materials of a scene file (docs/SCENE.md).
//
// Shape (every key written by materialToJson; every key optional for materialFromJson):
//   version          1 (integer; another value is an error)
//   shader           "phong" | "blinn"
//   ambient, diffuse, specular   [r, g, b], display-space 0–1
//   specular_level   0–9.99 (UI % / 100)
//   glossiness       0–1 (UI / 100)
//   exponent         the specular exponent n (derived: 2^(10g), Blinn 4·2^(10g)). On reading, a
//                    value different from the derived one (relative 1e-5) sets exponent_override.
//   exponent_override  true when n was set directly (written only then)
//   soften           0–1
//   k_mode           "soften" | "inside_const" | "outside_const"   (extra key: the paper's k)
//   k                0–1                                             (extra key)
//   self_illum       number 0–1 (mono) or [r, g, b] (colour mode; the mono amount, which has no
//                    effect then, is not written and reads back as 0)
//   opacity          0–1
//   two_sided, faceted, wire   booleans  (faceted and wire: extra keys)
//   maps             {channel: map}, channel ∈ diffuse, specular, specular_level, glossiness,
//                    opacity, bump, self_illum, reflection, texture2; map =
//                    {file, amount, uv_scale [u,v], uv_offset [u,v], uv_rotation_deg,
//                     tiling "wrap"|"mirror"|"clamp", blur, invert, alpha_source}
//                    (uv values in 3ds Max's convention, model/mapping.h; file required)
//   name             string (extra key; read, written only when non-empty)
//   source_3ds       accepted and ignored here (schema/raw_json.h writes and reads it)
// Floats are written as the shortest decimal that reads back as the same float, so
// materialFromJson(materialToJson(m)) == m field by field.
//
// Errors (unknown key, wrong type, bad enum string, bad version) are Error diagnostics whose
// `where` is the key path: `where` + "." + key (e.g. "materials.green.maps.diffuse.tiling").
// Out-of-range numbers are clamped with a warning (model/shading.h sanitizeMaterial). Missing
// keys keep the 3ds Max defaults of model/material.h.
#include <nlohmann/json.hpp>
#include <string>

#include "model/material.h"

namespace p3ds {

class Diagnostics;

inline constexpr int kPhongJsonVersion = 1;

nlohmann::json materialToJson(const Material& m);

Material materialFromJson(const nlohmann::json& j, Diagnostics& diag, const std::string& where);

}  // namespace p3ds
