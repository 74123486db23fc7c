# 3ds2gltf: .3ds / .mli → glTF 2.0 (SPEC §8).
if(NOT TARGET p3ds_gltf)
  return()
endif()
add_executable(3ds2gltf main.cpp)
target_link_libraries(3ds2gltf PRIVATE p3ds::gltf p3ds::core Threads::Threads p3ds::warnings)
install(TARGETS 3ds2gltf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Start-up dominates small conversions: loading libstdc++.so costs ~3 ms of a ~5 ms run (measured
# with perf stat on the corpus); link it statically (GCC's runtime exception allows this).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT P3DS_SANITIZE)
  target_link_options(3ds2gltf PRIVATE -static-libstdc++ -static-libgcc)
endif()
