#pragma once
// Properties every read3ds() result must have, whatever the bytes (reader/reader.h contract).
// Shared by the fuzz targets (which abort on a violation) and the mutation test (which reports).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "reader/reader.h"

namespace p3ds::fuzz {

// Violations of the structural invariants of one result, as readable lines (empty: all hold):
//  - every face index a, b, c < points.size(); every group face index < faces.size();
//  - smoothing is empty or one per face;
//  - nothing larger than the bytes could hold: points·12, faces·8, uvs·8, point flags·2,
//    group entries·2 and every string are bounded by the input size (counts are checked
//    against the bytes present before allocating);
//  - ok == false leaves no materials or objects; every diagnostic has a message and carries
//    the file name given; offsets lie inside the input;
//  - materialsOnly (`materials_only`): no mesh contents, lights, cameras or keyframer.
std::vector<std::string> checkReadResult(const ReadResult& r, size_t input_size, const std::string& filename,
                                         bool materials_only);

// The materials read with ReadOptions::materialsOnly() must equal those of a full read
// (same count, names, offsets and map file names): skipping other data must not change them.
std::vector<std::string> compareMaterials(const raw::File& full, const raw::File& only);

}  // namespace p3ds::fuzz
