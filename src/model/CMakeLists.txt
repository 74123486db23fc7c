# model: the canonical Phong material (material.h), the 3ds Max shading law (shading.h) and the
# raw .3ds → canonical mapping (mapping.h). Standard library and GLM only (plus the reader's
# raw types: ColorChunk::resolved() lives in p3ds_reader).
file(GLOB P3DS_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(p3ds_model ${P3DS_MODEL_SOURCES})
add_library(p3ds::model ALIAS p3ds_model)
target_link_libraries(p3ds_model PUBLIC p3ds::core p3ds::reader glm::glm PRIVATE p3ds::warnings)
