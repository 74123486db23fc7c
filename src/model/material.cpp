// Names of the canonical map channels: the keys of extras.phong.maps (docs/GLTF.md §3).
#include "model/material.h"

namespace p3ds {

const char* mapChannelName(MapChannel c) {
  switch (c) {
    case MapChannel::Diffuse:
      return "diffuse";
    case MapChannel::Specular:
      return "specular";
    case MapChannel::SpecularLevel:
      return "specular_level";
    case MapChannel::Glossiness:
      return "glossiness";
    case MapChannel::Opacity:
      return "opacity";
    case MapChannel::Bump:
      return "bump";
    case MapChannel::SelfIllum:
      return "self_illum";
    case MapChannel::Reflection:
      return "reflection";
    case MapChannel::Texture2:
      return "texture2";
  }
  return "unknown";
}

}  // namespace p3ds
