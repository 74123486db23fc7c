# 3ds2gltf: .3ds / .mli → glTF 2.0 (SPEC §8).
if(NOT TARGET p3ds_gltf)
  return()
endif()
add_executable(3ds2gltf main.cpp)
target_link_libraries(3ds2gltf PRIVATE p3ds::gltf p3ds::core Threads::Threads p3ds::warnings)
install(TARGETS 3ds2gltf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
