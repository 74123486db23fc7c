# One GoogleTest binary per module (tests/<module>/), all registered with CTest.
# Tests that read ../shared/corpus skip with a message when it is absent.
include(GoogleTest)
set(P3DS_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "Real .3ds corpus (optional)")

foreach(dir support reader model schema scene image tracer gltf figures bench cli fuzz hardening)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
