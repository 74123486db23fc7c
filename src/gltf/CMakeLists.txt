# gltf: canonical Scene → glTF 2.0 (tinygltf, included by gltf_writer.cpp only), and extras.phong
# back. Debian's libtinygltf.so is not linked: gltf_writer.cpp compiles the header-only
# implementation without stb (images are copied/embedded as bytes, never decoded).
add_library(p3ds_gltf gltf_writer.cpp convert.cpp)
add_library(p3ds::gltf ALIAS p3ds_gltf)
get_target_property(P3DS_TINYGLTF_INCLUDE TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(p3ds_gltf SYSTEM PRIVATE ${P3DS_TINYGLTF_INCLUDE})
target_link_libraries(p3ds_gltf PUBLIC p3ds::core p3ds::scene p3ds::model p3ds::schema p3ds::reader glm::glm
                      nlohmann_json::nlohmann_json PRIVATE p3ds::warnings)
# One section per function and object, so that the programs' --gc-sections link drops what they
# do not call (tinygltf's loader and file-system callbacks, unused nlohmann instantiations).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(p3ds_gltf PRIVATE -ffunction-sections -fdata-sections)
endif()
