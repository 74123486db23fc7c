# model: the canonical Phong material (material.h), the 3ds Max shading law (shading.h), the glTF
# 2.0 BRDF (gltf_brdf.h), the
# texture-map helpers (mapping.h) and the keyframer's curves (tracks.h, keyframer.h). Standard
# library and GLM only.
file(GLOB P3DS_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(p3ds_model ${P3DS_MODEL_SOURCES})
add_library(p3ds::model ALIAS p3ds_model)
target_link_libraries(p3ds_model PUBLIC p3ds::core glm::glm PRIVATE p3ds::warnings)
