# reader: bounds-checked .3ds / .mli chunk walk into raw::File. Standard library and GLM only.
add_library(p3ds_reader reader.cpp byte_source.cpp cursor.cpp read_material.cpp read_object.cpp read_mesh.cpp read_keyframer.cpp chunk_names.cpp)
add_library(p3ds::reader ALIAS p3ds_reader)
target_link_libraries(p3ds_reader PUBLIC p3ds::core glm::glm PRIVATE p3ds::warnings)
