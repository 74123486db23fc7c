# schema: JSON forms of the raw .3ds material (source_3ds) and of the canonical Phong material
# (extras.phong, docs/GLTF.md §3), both ways; the checks every JSON reader shares; JSON text.
file(GLOB P3DS_SCHEMA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(p3ds_schema ${P3DS_SCHEMA_SOURCES})
add_library(p3ds::schema ALIAS p3ds_schema)
target_link_libraries(p3ds_schema PUBLIC p3ds::core p3ds::reader p3ds::model nlohmann_json::nlohmann_json glm::glm
                      PRIVATE p3ds::warnings)
