#pragma once
// Raw contents of the keyframer section (KFDATA) of a .3ds file, as stored; read by
// read_keyframer.cpp. Field conventions as in raw3ds.h.
#include <cstdint>
#include <string>

namespace p3ds::raw {

// KFHDR: the keyframer header; its name tells which program wrote the file (3ds Max writes
// revision 5 and "MAXSCENE").
struct KeyframerHeader {
  int16_t revision = 0;
  std::string name;
  int32_t animation_length = 0;  // frames
};

}  // namespace p3ds::raw
