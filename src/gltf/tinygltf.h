#pragma once
// tinygltf 2.7 for this module only (internal header; no other module includes tiny_gltf.h).
// Debian's libtinygltf.so is built with stb_image; write.cpp compiles the implementation
// (TINYGLTF_IMPLEMENTATION defined before this header) without any image codec: images are
// copied or embedded as bytes, never decoded, so nothing in the process needs stb.
// POSIX I/O first: the implementation includes nlohmann/json.hpp under "visibility
// push(hidden)", and a libc function first declared there would be a hidden (unlinkable)
// reference.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>
