# p3ds::cli: the command-line layer both programs share (args.h: option values, range-checked
# numbers, usage errors, diagnostics). Core only, so 3ds2gltf links nothing more for it.
add_library(p3ds_cli args.cpp file_names.cpp)
add_library(p3ds::cli ALIAS p3ds_cli)
target_link_libraries(p3ds_cli PUBLIC p3ds::core PRIVATE p3ds::warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(p3ds_cli PRIVATE -ffunction-sections -fdata-sections)
endif()

# phong3ds: one executable; each subcommand is a cmd_*.cpp that registers itself.
# Keep this executable lean: it must not link OpenImageIO (≈200 ms of start-up); image/ loads
# its OpenImageIO plugin at run time only when a texture or an EXR is involved.
file(GLOB P3DS_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(phong3ds main.cpp render_output.cpp ${P3DS_CLI_COMMANDS})
target_link_libraries(phong3ds PRIVATE p3ds::cli p3ds::core p3ds::reader p3ds::import p3ds::model p3ds::schema p3ds::scene
                      p3ds::image p3ds::tracer p3ds::gltf p3ds::viewer p3ds::figures p3ds::warnings)
# `phong3ds bench` runs the benchmarks only when they are built (-DP3DS_BENCH=ON, the default).
if(P3DS_BENCH)
  target_link_libraries(phong3ds PRIVATE p3ds::bench)
  target_compile_definitions(phong3ds PRIVATE P3DS_HAVE_BENCH=1)
endif()
# libstdc++ and libgcc linked in: resolving the C++ runtime's symbols is most of the dynamic
# loader's work at start-up (phong3ds --version: 8.3 → 7.0 ms under load). The image
# plugin, dlopen()ed for EXR and textures, keeps the shared libstdc++ OpenImageIO needs; the
# two never exchange C++ objects (the plugin ABI is C: image/oiio_plugin_abi.h). Not under the
# sanitizers or fuzzing (their runtimes expect the shared C++ runtime).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT P3DS_SANITIZE AND NOT P3DS_FUZZ)
  target_link_options(phong3ds PRIVATE -static-libstdc++ -static-libgcc)
endif()
install(TARGETS phong3ds RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
