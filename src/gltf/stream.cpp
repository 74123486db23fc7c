// The binary buffer: views at 4-aligned offsets, produced into one staging block and streamed
// to the .bin (.gltf) or kept to be produced again after the JSON (.glb), and accessor bounds.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "gltf/builder.h"

namespace p3ds::gltf {

size_t Builder::addView(size_t bytes, int target, const uint8_t* direct, ViewFill fill, bool need_bytes,
                        const uint8_t** produced) {
  const size_t offset = (bin_size_ + 3) & ~size_t{3};
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = offset;
  v.byteLength = bytes;
  v.target = target;
  model_.bufferViews.push_back(v);
  const size_t pad = offset - bin_size_;
  bin_size_ = offset + bytes;
  const bool stream = !opt_.binary;  // .gltf: the .bin is written now, view by view
  const uint8_t* data = direct;
  if (!direct && (stream || need_bytes)) data = produce(bytes, fill);
  if (produced) *produced = data;
  if (stream && write_ok_) {
    static const uint8_t zeros[4] = {0, 0, 0, 0};
    if (!bin_file_) bin_file_ = std::make_unique<AtomicFile>(binPath(), opt_.inputs);
    write_ok_ = bin_file_->ok() && (pad == 0 || bin_file_->write(std::span<const uint8_t>(zeros, pad))) &&
                bin_file_->write(std::span<const uint8_t>(data, bytes));
  }
  if (!stream) views_.push_back({bytes, pad, direct, std::move(fill)});
  return model_.bufferViews.size() - 1;
}

const uint8_t* Builder::produce(size_t bytes, const ViewFill& fill) {
  if (bytes > stage_cap_) {
    // Uninitialised on purpose: every byte is written by fill (zeroing first would touch every
    // page twice).
    stage_.reset(new uint8_t[bytes]);
    stage_cap_ = bytes;
  }
  fill(stage_.get());
  return stage_.get();
}

bool Builder::writeGlbViews(AtomicFile& f) {
  static const uint8_t zeros[4] = {0, 0, 0, 0};
  for (const PendingView& v : views_) {
    if (v.pad && !f.write(std::span<const uint8_t>(zeros, v.pad))) return false;
    const uint8_t* data = v.direct ? v.direct : produce(v.bytes, v.fill);
    if (!f.write(std::span<const uint8_t>(data, v.bytes))) return false;
  }
  const size_t tail = binPadded() - bin_size_;
  return tail == 0 || f.write(std::span<const uint8_t>(zeros, tail));
}

namespace {

// Bounds of `count` tuples of C floats. Kept in float: every value is a float, so the float
// minimum and maximum are exactly the double ones the accessor stores (same comparisons, same
// choice between −0 and +0), at a fraction of the cost.
template <int C>
void floatBounds(const float* data, size_t count, double* mn_out, double* mx_out) {
  float mn[C], mx[C];
  for (int c = 0; c < C; ++c) mn[c] = INFINITY, mx[c] = -INFINITY;
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < C; ++c) {
      const float v = data[i * C + static_cast<size_t>(c)];
      assert(std::isfinite(v));
      mn[c] = std::min(mn[c], v);
      mx[c] = std::max(mx[c], v);
    }
  for (int c = 0; c < C; ++c) mn_out[c] = static_cast<double>(mn[c]), mx_out[c] = static_cast<double>(mx[c]);
}

}  // namespace

int Builder::addAccessorVec(size_t view, int type, size_t count, const float* data, int comps) {
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(view);
  a.byteOffset = 0;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.count = count;
  a.type = type;
  std::vector<double> mn(static_cast<size_t>(comps)), mx(static_cast<size_t>(comps));
  if (comps == 3)
    floatBounds<3>(data, count, mn.data(), mx.data());
  else if (comps == 2)
    floatBounds<2>(data, count, mn.data(), mx.data());
  else {
    std::fill(mn.begin(), mn.end(), INFINITY);
    std::fill(mx.begin(), mx.end(), -INFINITY);
    for (size_t i = 0; i < count; ++i)
      for (int c = 0; c < comps; ++c) {
        double v = static_cast<double>(data[i * static_cast<size_t>(comps) + static_cast<size_t>(c)]);
        assert(std::isfinite(v));
        mn[static_cast<size_t>(c)] = std::min(mn[static_cast<size_t>(c)], v);
        mx[static_cast<size_t>(c)] = std::max(mx[static_cast<size_t>(c)], v);
      }
  }
  a.minValues = std::move(mn);
  a.maxValues = std::move(mx);
  model_.accessors.push_back(std::move(a));
  return static_cast<int>(model_.accessors.size() - 1);
}

}  // namespace p3ds::gltf
