#pragma once
// Raw contents of a .3ds file's keyframer (KFDATA 0xB000), as stored: the segment, the nodes
// with their header chunks and tracks, every key with its header. No interpretation here: the
// curves are evaluated by model/tracks.h, the hierarchy is built by the import layer.
//
// Layout (Autodesk 3DS File Toolkit R3, lib3ds 1.3 node.c / tracks.c / tcb.c): a track chunk
// holds a track header — flags u16, two reserved u32, key count u32 — then the keys. A key is a
// key header — frame i32, flags u16, then one f32 per set flag bit in the order tension (0x01),
// continuity (0x02), bias (0x04), ease to (0x08), ease from (0x10) — followed by the value:
// 3 × f32 (position, scale, colour), angle f32 (radians) + axis 3 × f32 (rotation), f32 (FOV
// and hotspot / falloff in degrees, roll in degrees), a NUL-terminated name (morph), nothing
// (hide: each key toggles visibility).
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace p3ds::raw {

struct KeyHeader {
  int32_t frame = 0;
  uint16_t flags = 0;  // which of the optional fields follow (bits 0x01..0x10 as listed above)
  std::optional<float> tension, continuity, bias, ease_to, ease_from;
};

struct RotationValue {
  float angle = 0;  // radians, relative to the previous key
  glm::vec3 axis{0.0f};
};
struct NoValue {};  // HIDE_TRACK_TAG keys carry only their header

template <class V>
struct TrackKey {
  KeyHeader header;
  V value{};
};

template <class V>
struct Track {
  uint16_t flags = 0;  // bits 0x1 repeat, 0x2 smooth (loop); 0x8..0x20 lock X/Y/Z; 0x100.. unlink
  std::array<uint32_t, 2> reserved{};
  uint32_t key_count = 0;         // as the header claims
  std::vector<TrackKey<V>> keys;  // the keys present (fewer than key_count when the chunk ends early)
  uint64_t offset = 0;            // byte offset of the track chunk's header
};

// NODE_HDR 0xB010.
struct NodeHeader {
  std::string name;  // the object's name, "$$$DUMMY" for a dummy, "$AMBIENT$" for the ambient node
  uint16_t flags1 = 0, flags2 = 0;
  uint16_t parent = 0xFFFF;  // the parent's node id (NODE_ID, or the node's index), 0xFFFF = root
};

// One node chunk of KFDATA.
struct KeyframerNode {
  uint16_t tag = 0;  // 0xB001 AMBIENT_NODE_TAG, 0xB002 OBJECT_NODE_TAG, 0xB003 CAMERA_NODE_TAG,
                     // 0xB004 TARGET_NODE_TAG, 0xB005 LIGHT_NODE_TAG, 0xB006 L_TARGET_NODE_TAG,
                     // 0xB007 SPOTLIGHT_NODE_TAG
  std::optional<uint16_t> node_id;                    // 0xB030 NODE_ID
  std::optional<NodeHeader> header;                   // 0xB010 NODE_HDR
  std::optional<std::string> instance_name;           // 0xB011 INSTANCE_NAME (dummy: the group's name)
  std::optional<glm::vec3> pivot;                     // 0xB013 PIVOT
  std::optional<std::array<glm::vec3, 2>> bound_box;  // 0xB014 BOUNDBOX: min, max
  std::optional<float> morph_smooth;                  // 0xB015 MORPH_SMOOTH, degrees
  std::optional<Track<glm::vec3>> position;           // 0xB020 POS_TRACK_TAG
  std::optional<Track<RotationValue>> rotation;       // 0xB021 ROT_TRACK_TAG
  std::optional<Track<glm::vec3>> scale;              // 0xB022 SCL_TRACK_TAG
  std::optional<Track<float>> fov;                    // 0xB023 FOV_TRACK_TAG, degrees
  std::optional<Track<float>> roll;                   // 0xB024 ROLL_TRACK_TAG, degrees
  std::optional<Track<glm::vec3>> color;              // 0xB025 COL_TRACK_TAG
  std::optional<Track<std::string>> morph;            // 0xB026 MORPH_TRACK_TAG: object names
  std::optional<Track<float>> hotspot;                // 0xB027 HOT_TRACK_TAG, degrees
  std::optional<Track<float>> falloff;                // 0xB028 FALL_TRACK_TAG, degrees
  std::optional<Track<NoValue>> hide;                 // 0xB029 HIDE_TRACK_TAG
  uint64_t offset = 0;                                // byte offset of the node chunk's header
};

// KFHDR 0xB00A: the keyframer header; its name tells which program wrote the file (3ds Max
// writes revision 5 and "MAXSCENE").
struct KeyframerHeader {
  int16_t revision = 0;
  std::string name;
  int32_t animation_length = 0;  // frames
};

// KFDATA's contents besides KFHDR.
struct Keyframer {
  std::optional<std::array<int32_t, 2>> segment;  // 0xB008 KFSEG: first and last frame
  std::optional<int32_t> current_frame;           // 0xB009 KFCURTIME
  std::vector<KeyframerNode> nodes;               // in file order
};

}  // namespace p3ds::raw
