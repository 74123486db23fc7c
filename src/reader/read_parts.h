#pragma once
// The reader's decoders, one file each (internal to reader/): reader.cpp walks the file and
// hands each chunk it recognises to one of these.
#include "reader/cursor.h"
#include "reader/reader.h"

namespace p3ds::read3ds_detail {

// read_material.cpp: colours, percentages, MAT_ENTRY with its maps.
// A colour sub-chunk (COLOR_F, COLOR_24, LIN_COLOR_24, LIN_COLOR_F) into col; false for any
// other id (nothing read).
bool readColorSub(Walker& w, const Chunk& c, raw::ColorChunk& col);
// A chunk whose children are colour sub-chunks (MAT_AMBIENT, AMBIENT_LIGHT, ...).
raw::ColorChunk readColor(Walker& w, const Chunk& c);
raw::Material readMaterial(Walker& w, const Chunk& c);

// read_object.cpp: NAMED_OBJECT and the light and camera it may hold; its mesh through readMesh.
raw::Object readNamedObject(Walker& w, const Chunk& c, const ReadOptions& options);

// read_mesh.cpp: N_TRI_OBJECT (points, faces with their groups, UVs, matrix), cross-checked.
raw::Mesh readMesh(Walker& w, const Chunk& c);

// read_keyframer.cpp: KFDATA into file.keyframer (KFHDR) and file.kfdata (segment, nodes).
void readKeyframer(Walker& w, const Chunk& c, raw::File& file);

}  // namespace p3ds::read3ds_detail
