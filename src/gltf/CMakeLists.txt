# gltf: canonical Scene → glTF 2.0, extras.phong back, and any glTF 2.0 file → Scene (read_scene.cpp). One file per step of the pipeline
# (builder.h lists them); tinygltf is included by this module only (tinygltf.h), its
# implementation compiled in write.cpp without stb (images are copied or embedded as bytes, never
# decoded), so Debian's libtinygltf.so is not linked.
add_library(p3ds_gltf write.cpp material.cpp pbr_fit.cpp image.cpp mesh.cpp node.cpp poses.cpp animation.cpp light.cpp stream.cpp
                      json.cpp read.cpp read_scene.cpp uv_transform.cpp)
# Compiled as one translation unit (write.cpp first: it defines TINYGLTF_IMPLEMENTATION), so the
# program's code is laid out as compactly as from a single file: measured on a 12-face cube,
# 3ds2gltf's text 2.62 MB and 62 page faults as separate units, 2.52 MB and 56 faults as one.
set_target_properties(p3ds_gltf PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
add_library(p3ds::gltf ALIAS p3ds_gltf)
get_target_property(P3DS_TINYGLTF_INCLUDE TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(p3ds_gltf SYSTEM PRIVATE ${P3DS_TINYGLTF_INCLUDE})
target_link_libraries(p3ds_gltf PUBLIC p3ds::core p3ds::scene p3ds::model p3ds::schema glm::glm
                                       nlohmann_json::nlohmann_json PRIVATE p3ds::texconv p3ds::warnings)
# Images of a format glTF does not carry are converted by the p3ds-texconv helper (image/texconv.h).
add_dependencies(p3ds_gltf p3ds-texconv)
# One section per function and object, so that the programs' --gc-sections link drops what they
# do not call (tinygltf's loader and file-system callbacks, unused nlohmann instantiations).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(p3ds_gltf PRIVATE -ffunction-sections -fdata-sections)
endif()
