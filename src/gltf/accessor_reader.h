#pragma once
// The previewer's glTF reading (read_scene.cpp): accessors decoded into doubles, every component
// type and layout the specification allows, each checked against its buffer view and buffer
// before anything is allocated for it. Internal to src/gltf.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "gltf/tinygltf.h"

namespace p3ds::gltf {

// One accessor's elements as doubles (normalized integers mapped to [0,1] / [−1,1] as the
// specification says), bounds-checked against its buffer view and buffer; sparse values applied.
class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& m, std::string& error) : m_(m), error_(error) {}

  // Reads accessor `index` with `want` components per element (its type must have that many).
  bool read(int index, int want, std::vector<double>& out, const std::string& what) {
    if (index < 0 || static_cast<size_t>(index) >= m_.accessors.size())
      return fail(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = m_.accessors[static_cast<size_t>(index)];
    const int nc = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    const int cs = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    const std::string where = what + " (accessor " + std::to_string(index) + ")";
    if (nc != want)
      return fail(where + ": has " + std::to_string(nc) + " components, expected " + std::to_string(want));
    if (cs <= 0) return fail(where + ": invalid componentType " + std::to_string(a.componentType));
    const size_t count = a.count;
    // Memory follows the file: an accessor with a buffer view is bounded by its bytes (checked
    // in readView, before anything is allocated for it); one without (zeros, or sparse only) by
    // 2^24 elements.
    if (a.bufferView < 0 && count > (size_t{1} << 24))
      return fail(where + ": " + std::to_string(count) + " elements without a bufferView");
    if (a.bufferView >= 0 && !fits(a.bufferView, a.byteOffset, a.componentType, nc, count, where))
      return false;
    out.assign(count * static_cast<size_t>(nc), 0.0);
    if (a.bufferView >= 0) {
      if (!readView(a.bufferView, a.byteOffset, a.componentType, a.normalized, nc, count, out.data(), where))
        return false;
    }
    if (a.sparse.isSparse) {
      const auto& sp = a.sparse;
      const size_t n = static_cast<size_t>(std::max(sp.count, 0));
      if (n > count) return fail(where + ": more sparse values than elements");
      std::vector<double> idx(n), val(n * static_cast<size_t>(nc));
      if (!readView(sp.indices.bufferView, static_cast<size_t>(sp.indices.byteOffset),
                    sp.indices.componentType, false, 1, n, idx.data(), where + " sparse indices") ||
          !readView(sp.values.bufferView, static_cast<size_t>(sp.values.byteOffset), a.componentType,
                    a.normalized, nc, n, val.data(), where + " sparse values"))
        return false;
      for (size_t i = 0; i < n; ++i) {
        if (!(idx[i] >= 0.0 && idx[i] < static_cast<double>(count)))
          return fail(where + ": sparse index " + std::to_string(idx[i]) + " out of range");
        const size_t e = static_cast<size_t>(idx[i]);
        for (int c = 0; c < nc; ++c) out[e * nc + c] = val[i * nc + c];
      }
    }
    for (double v : out)
      if (!std::isfinite(v)) return fail(where + ": non-finite value");
    return true;
  }

 private:
  bool fail(const std::string& e) {
    error_ = e;
    return false;
  }

  // True when `count` elements of nc components of `type` from byte `offset` lie inside buffer view
  // `view` and its buffer.
  bool fits(int view, size_t offset, int type, int nc, size_t count, const std::string& where) {
    if (view < 0 || static_cast<size_t>(view) >= m_.bufferViews.size())
      return fail(where + ": bufferView " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& bv = m_.bufferViews[static_cast<size_t>(view)];
    if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= m_.buffers.size())
      return fail(where + ": buffer " + std::to_string(bv.buffer) + " does not exist");
    const size_t size = m_.buffers[static_cast<size_t>(bv.buffer)].data.size();
    const int cs = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(type));
    if (cs <= 0) return fail(where + ": invalid componentType " + std::to_string(type));
    const size_t elem = static_cast<size_t>(cs) * static_cast<size_t>(nc);
    const size_t stride = bv.byteStride ? bv.byteStride : elem;
    if (bv.byteOffset > size || bv.byteLength > size - bv.byteOffset)
      return fail(where + ": bufferView " + std::to_string(view) + " extends past its buffer");
    if (count > 0 && (offset > bv.byteLength || (count - 1) > (bv.byteLength - offset) / stride ||
                      (count - 1) * stride + elem > bv.byteLength - offset))
      return fail(where + ": " + std::to_string(count) + " elements extend past bufferView " +
                  std::to_string(view));
    return true;
  }

  bool readView(int view, size_t offset, int type, bool normalized, int nc, size_t count, double* out,
                const std::string& where) {
    if (!fits(view, offset, type, nc, count, where)) return false;
    const tinygltf::BufferView& bv = m_.bufferViews[static_cast<size_t>(view)];
    const std::vector<unsigned char>& buf = m_.buffers[static_cast<size_t>(bv.buffer)].data;
    const int cs = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(type));
    const size_t stride = bv.byteStride ? bv.byteStride : static_cast<size_t>(cs) * static_cast<size_t>(nc);
    const unsigned char* base = buf.data() + bv.byteOffset + offset;
    for (size_t i = 0; i < count; ++i)
      for (int c = 0; c < nc; ++c) {
        const unsigned char* p = base + i * stride + static_cast<size_t>(c * cs);
        double v = 0.0;
        switch (type) {
          case TINYGLTF_COMPONENT_TYPE_BYTE: {
            int8_t x;
            std::memcpy(&x, p, 1);
            v = normalized ? std::max(x / 127.0, -1.0) : x;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            v = normalized ? p[0] / 255.0 : p[0];
            break;
          case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t x;
            std::memcpy(&x, p, 2);
            v = normalized ? std::max(x / 32767.0, -1.0) : x;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t x;
            std::memcpy(&x, p, 2);
            v = normalized ? x / 65535.0 : x;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            uint32_t x;
            std::memcpy(&x, p, 4);
            v = x;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float x;
            std::memcpy(&x, p, 4);
            v = static_cast<double>(x);
            break;
          }
          default:
            return fail(where + ": componentType " + std::to_string(type) + " is not valid here");
        }
        out[i * static_cast<size_t>(nc) + static_cast<size_t>(c)] = v;
      }
    return true;
  }

  const tinygltf::Model& m_;
  std::string& error_;
};

}  // namespace p3ds::gltf
