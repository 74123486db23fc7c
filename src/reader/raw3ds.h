#pragma once
// Raw contents of a .3ds / .mli file, as stored: every field under its chunk name, with
// std::optional telling "absent" apart from "present with value". No interpretation happens
// here: percentages keep their kind and raw value, colours keep every sub-chunk kind that was
// present. The mapping onto the canonical Phong material lives in the import layer.
//
// Units: lengths in file units (before MASTER_SCALE), angles as stored (MAT_MAP_ANG in degrees,
// camera roll in degrees, lens in mm), colours as stored (float 0..1 or byte 0..255).
// The chunks and their payloads: docs/FORMAT_3DS.md; the ids: reader/chunk_ids.h. The
// keyframer's types (KFDATA) are in raw_keyframer.h.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "reader/chunk_ids.h"
#include "reader/raw_keyframer.h"

namespace p3ds::raw {

using Rgb8 = std::array<uint8_t, 3>;
using RgbF = std::array<float, 3>;

// The colour sub-chunks of one colour chunk (MAT_AMBIENT, MAT_DIFFUSE, MAT_SPECULAR,
// AMBIENT_LIGHT, a light's colour). A repeated sub-chunk of one kind: the last one wins.
struct ColorChunk {
  std::optional<RgbF> color_f;       // 0x0010 COLOR_F, display (gamma-corrected) colour
  std::optional<Rgb8> color_24;      // 0x0011 COLOR_24, display colour (3ds Max writes only this)
  std::optional<Rgb8> lin_color_24;  // 0x0012 LIN_COLOR_24, linear colour
  std::optional<RgbF> lin_color_f;   // 0x0013 LIN_COLOR_F, linear colour

  // Which one counts is the import layer's rule (import/material.h resolvedColor).
  bool empty() const { return !color_f && !color_24 && !lin_color_24 && !lin_color_f; }
};

// A percentage sub-chunk: 0x0030 INT_PERCENTAGE (int16, 0..100) or 0x0031 FLOAT_PERCENTAGE
// (float, a fraction 0..1 — not 0..100).
struct Percent {
  enum class Kind : uint8_t { Int, Float };
  Kind kind = Kind::Int;
  int16_t int_value = 0;  // valid when kind == Int
  float float_value = 0;  // valid when kind == Float
  // As a fraction: int_value / 100, or float_value as is.
  double fraction() const { return kind == Kind::Int ? int_value / 100.0 : static_cast<double>(float_value); }
};

// Map channels, in the order of kMapChunkIds / kMaskChunkIds.
enum class MapSlot : uint8_t {
  Texture1,
  Texture2,
  Opacity,
  Bump,
  Specular,
  Shininess,
  SelfIllum,
  Reflection
};
inline constexpr size_t kMapSlotCount = 8;

// The chunk that holds each slot's map and its mask, indexed by MapSlot.
inline constexpr std::array<uint16_t, kMapSlotCount> kMapChunkIds = {
    chunk::MAT_TEXMAP,  chunk::MAT_TEX2MAP, chunk::MAT_OPACMAP,  chunk::MAT_BUMPMAP,
    chunk::MAT_SPECMAP, chunk::MAT_SHINMAP, chunk::MAT_SELFIMAP, chunk::MAT_REFLMAP};
inline constexpr std::array<uint16_t, kMapSlotCount> kMaskChunkIds = {
    chunk::MAT_TEXMASK,  chunk::MAT_TEX2MASK, chunk::MAT_OPACMASK,  chunk::MAT_BUMPMASK,
    chunk::MAT_SPECMASK, chunk::MAT_SHINMASK, chunk::MAT_SELFIMASK, chunk::MAT_REFLMASK};

// One map block (a map or a mask). Every sub-chunk optional, as stored.
struct MapBlock {
  uint16_t chunk_id = 0;                 // which chunk held it (e.g. 0xA200)
  std::optional<Percent> amount;         // 0x0030/0x0031: map amount
  std::optional<std::string> file;       // 0xA300 MAT_MAPNAME, as stored (NUL or chunk end)
  std::optional<uint16_t> tiling;        // 0xA351 MAT_MAP_TILING flag bits (TEX_*)
  std::optional<uint16_t> tiling_old;    // 0xA350 MAT_MAP_TILINGOLD
  std::optional<float> blur;             // 0xA353 MAT_MAP_TEXBLUR, fraction
  std::optional<float> blur_old;         // 0xA352 MAT_MAP_TEXBLUR_OLD
  std::optional<float> u_scale;          // 0xA354 MAT_MAP_USCALE
  std::optional<float> v_scale;          // 0xA356 MAT_MAP_VSCALE
  std::optional<float> u_offset;         // 0xA358 MAT_MAP_UOFFSET
  std::optional<float> v_offset;         // 0xA35A MAT_MAP_VOFFSET
  std::optional<float> rotation_deg;     // 0xA35C MAT_MAP_ANG, degrees
  std::optional<Rgb8> col1, col2;        // 0xA360 / 0xA362 MAT_MAP_COL1 / COL2 (luma tint)
  std::optional<Rgb8> rcol, gcol, bcol;  // 0xA364 / 0xA366 / 0xA368 RGB tint targets
  std::optional<int16_t> bump_percent;   // 0xA252 MAT_BUMP_PERCENT (raw int16, bump map only)
  uint64_t offset = 0;                   // byte offset of the block's header in the file
};

// MAT_ACUBIC 0xA310 (automatic reflection map parameters).
struct Acubic {
  int8_t shade = 0, antialias = 0;
  int16_t flags = 0;
  int32_t map_size = 0, nth_frame = 0;
};

// One MAT_ENTRY 0xAFFF.
struct Material {
  std::optional<std::string> name;      // 0xA000 MAT_NAME
  std::optional<ColorChunk> ambient;    // 0xA010 MAT_AMBIENT
  std::optional<ColorChunk> diffuse;    // 0xA020 MAT_DIFFUSE
  std::optional<ColorChunk> specular;   // 0xA030 MAT_SPECULAR
  std::optional<Percent> shininess;     // 0xA040 MAT_SHININESS (3ds Max Glossiness)
  std::optional<Percent> shin2pct;      // 0xA041 MAT_SHIN2PCT (Specular Level)
  std::optional<Percent> shin3pct;      // 0xA042 MAT_SHIN3PCT (meaning undocumented)
  std::optional<Percent> transparency;  // 0xA050 MAT_TRANSPARENCY
  std::optional<Percent> xpfall;        // 0xA052 MAT_XPFALL
  std::optional<Percent> refblur;       // 0xA053 MAT_REFBLUR
  std::optional<Percent> self_ilpct;    // 0xA084 MAT_SELF_ILPCT
  std::optional<float> wire_size;       // 0xA087 MAT_WIRESIZE
  std::optional<int16_t> shading;       // 0xA100 MAT_SHADING (0 wire..4 metal)
  std::optional<Acubic> acubic;         // 0xA310 MAT_ACUBIC
  // Flag chunks (no payload): true when present.
  bool self_illum = false;                                   // 0xA080 MAT_SELF_ILLUM
  bool two_side = false;                                     // 0xA081 MAT_TWO_SIDE
  bool decal = false;                                        // 0xA082 MAT_DECAL
  bool additive = false;                                     // 0xA083 MAT_ADDITIVE
  bool wire = false;                                         // 0xA085 MAT_WIRE
  bool supersample = false;                                  // 0xA086 MAT_SUPERSMP
  bool facemap = false;                                      // 0xA088 MAT_FACEMAP
  bool xpfallin = false;                                     // 0xA08A MAT_XPFALLIN
  bool phongsoft = false;                                    // 0xA08C MAT_PHONGSOFT
  bool wireabs = false;                                      // 0xA08E MAT_WIREABS
  bool use_xpfall = false;                                   // 0xA240 MAT_USE_XPFALL
  bool use_refblur = false;                                  // 0xA250 MAT_USE_REFBLUR
  std::array<std::optional<MapBlock>, kMapSlotCount> maps;   // indexed by MapSlot
  std::array<std::optional<MapBlock>, kMapSlotCount> masks;  // indexed by MapSlot
  uint64_t offset = 0;                                       // byte offset of the MAT_ENTRY header

  const std::optional<MapBlock>& map(MapSlot s) const { return maps[static_cast<size_t>(s)]; }
  const std::optional<MapBlock>& mask(MapSlot s) const { return masks[static_cast<size_t>(s)]; }
};

// FACE_ARRAY 0x4120 entry. flags: bit0 edge CA visible, bit1 BC, bit2 AB, bit3 U seam, bit4 V seam.
struct Face {
  uint16_t a = 0, b = 0, c = 0, flags = 0;
};

// MSH_MAT_GROUP 0x4130: faces need not be contiguous or sorted. Indices already checked
// against the face count (out-of-range ones are dropped with a diagnostic).
struct MaterialGroup {
  std::string material;
  std::vector<uint16_t> faces;
};

// N_TRI_OBJECT 0x4100.
struct Mesh {
  std::vector<glm::vec3> points;                // 0x4110 POINT_ARRAY, already in world space
  std::vector<uint16_t> point_flags;            // 0x4111 POINT_FLAG_ARRAY
  std::vector<glm::vec2> uvs;                   // 0x4140 TEX_VERTS, one per point, V up
  std::vector<Face> faces;                      // 0x4120 FACE_ARRAY (indices checked against points)
  std::vector<MaterialGroup> groups;            // 0x4130 MSH_MAT_GROUP, in file order
  std::vector<uint32_t> smoothing;              // 0x4150 SMOOTH_GROUP, empty or one per face
  std::optional<std::array<float, 12>> matrix;  // 0x4160 MESH_MATRIX: X, Y, Z axes, origin
  std::optional<uint8_t> color;                 // 0x4165 MESH_COLOR
  std::vector<std::string> boxmap;              // 0x4190 MSH_BOXMAP (6 names when present)
};

// N_DIRECT_LIGHT 0x4600.
struct Light {
  glm::vec3 position{0.0f};
  std::optional<ColorChunk> color;  // COLOR_F etc. directly inside the light
  std::optional<float> multiplier;  // 0x465B DL_MULTIPLIER
  bool off = false;                 // 0x4620 DL_OFF
  struct Spot {
    glm::vec3 target{0.0f};
    float hotspot_deg = 0, falloff_deg = 0;
  };
  std::optional<Spot> spot;                                   // 0x4610 DL_SPOTLIGHT
  std::optional<float> attenuation_inner, attenuation_outer;  // 0x4659 / 0x465A DL_INNER/OUTER_RANGE
  bool attenuate = false;                                     // 0x4625 DL_ATTENUATE
};

// N_CAMERA 0x4700.
struct Camera {
  glm::vec3 position{0.0f}, target{0.0f};
  float roll_deg = 0;
  float lens_mm = 0;                           // focal length of a 35 mm camera; fov_h = 2·atan(18 / lens)
  std::optional<float> near_range, far_range;  // 0x4720 CAM_RANGES
};

// NAMED_OBJECT 0x4000: exactly one of mesh / light / camera is usually set.
struct Object {
  std::string name;
  uint32_t flags = 0;  // bit (id − OBJ_HIDDEN) for each flag chunk OBJ_HIDDEN..OBJ_DONT_RCVSHADOW seen
  std::optional<Mesh> mesh;
  std::optional<Light> light;
  std::optional<Camera> camera;
  uint64_t offset = 0;
};

struct File {
  uint16_t root_id = 0;                      // 0x4D4D M3DMAGIC or 0x3DAA MLIBMAGIC
  std::optional<uint32_t> m3d_version;       // 0x0002 M3D_VERSION
  std::optional<uint32_t> mesh_version;      // 0x3D3E MESH_VERSION
  std::optional<float> master_scale;         // 0x0100 MASTER_SCALE
  std::optional<ColorChunk> ambient_light;   // 0x2100 AMBIENT_LIGHT (scene ambient)
  std::vector<Material> materials;           // in file order (duplicates kept)
  std::vector<Object> objects;               // in file order
  std::optional<KeyframerHeader> keyframer;  // 0xB00A KFHDR (raw_keyframer.h)
  std::optional<Keyframer> kfdata;           // 0xB000 KFDATA: segment and nodes (raw_keyframer.h)
  uint64_t size = 0;                         // bytes of the file
};

}  // namespace p3ds::raw
