# image: float RGB images; PNG via libpng (linked here); EXR, texture reading and text via the
# OpenImageIO plugin, a separate shared MODULE that p3ds_image dlopen()s only when needed, so
# that phong3ds never links OpenImageIO (≈200 ms of start-up, docs/PERFORMANCE.md "Floors").
add_library(p3ds_oiio_plugin MODULE oiio_plugin.cpp)
target_include_directories(p3ds_oiio_plugin PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(p3ds_oiio_plugin PRIVATE PkgConfig::OIIO p3ds::warnings)
set_target_properties(p3ds_oiio_plugin PROPERTIES OUTPUT_NAME p3ds_oiio_plugin PREFIX "lib"
                      CXX_VISIBILITY_PRESET hidden)
install(TARGETS p3ds_oiio_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/phong3ds)

add_library(p3ds_image image.cpp png.cpp plugin.cpp convert.cpp texture.cpp color_difference.cpp)
add_library(p3ds::image ALIAS p3ds_image)
target_link_libraries(p3ds_image PUBLIC p3ds::core glm::glm PRIVATE PNG::PNG ${CMAKE_DL_LIBS} p3ds::warnings)
# No floating-point traps are ever enabled in the project: without this GCC keeps float compares
# under branches and does not vectorise the pixel loops (toBytes: "control flow in loop").
target_compile_options(p3ds_image PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-trapping-math>)
# Where the installed plugin sits relative to the installed executable, and where the built one is.
file(RELATIVE_PATH P3DS_PLUGIN_REL_DIR "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/phong3ds")
target_compile_definitions(p3ds_image PRIVATE P3DS_PLUGIN_REL_DIR="${P3DS_PLUGIN_REL_DIR}"
                           P3DS_PLUGIN_BUILD_DIR="$<TARGET_FILE_DIR:p3ds_oiio_plugin>")
add_dependencies(p3ds_image p3ds_oiio_plugin)

# The image converter for programs that cannot load the plugin (3ds2gltf is linked statically):
# p3ds-texconv, dynamically linked, installed beside the plugin and spawned only when a texture
# needs converting (texconv.h); p3ds_texconv is the client those programs link (core only).
add_executable(p3ds-texconv texconv_main.cpp)
target_link_libraries(p3ds-texconv PRIVATE p3ds::image p3ds::warnings)
install(TARGETS p3ds-texconv RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/phong3ds)
add_library(p3ds_texconv texconv.cpp)
add_library(p3ds::texconv ALIAS p3ds_texconv)
target_link_libraries(p3ds_texconv PUBLIC p3ds::core PRIVATE p3ds::warnings)
target_compile_definitions(p3ds_texconv PRIVATE P3DS_TEXCONV_REL_DIR="${P3DS_PLUGIN_REL_DIR}"
                           P3DS_TEXCONV_BUILD_DIR="$<TARGET_FILE_DIR:p3ds-texconv>")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(p3ds_texconv PRIVATE -ffunction-sections -fdata-sections)
endif()
