# writer3ds: writes .3ds / .mli chunks (test fixtures, bundled samples, benchmark and fuzz inputs).
# Writes raw:: structures (reader/raw3ds.h) and, for malformed files, arbitrary ids, lengths
# and bytes.
add_library(p3ds_writer3ds writer3ds.cpp)
add_library(p3ds::writer3ds ALIAS p3ds_writer3ds)
target_link_libraries(p3ds_writer3ds PUBLIC p3ds::core p3ds::reader glm::glm PRIVATE p3ds::warnings)
