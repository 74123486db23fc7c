# gltf_tests: fixtures built with writer3ds, converted and checked by hand-derived values; the
# extras.phong round trip (fixtures + corpus); the 3ds2gltf command line. The Khronos validator
# and three.js checks run node over every fixture and corpus conversion (skipped without
# tests/js/node_modules).
if(NOT TARGET p3ds_gltf OR NOT TARGET p3ds_writer3ds)
  return()
endif()
file(GLOB GLTF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gltf_tests ${GLTF_TEST_SOURCES})
target_link_libraries(gltf_tests PRIVATE p3ds::gltf p3ds::writer3ds p3ds::reader p3ds::test_support GTest::gtest_main p3ds::warnings)
target_compile_definitions(gltf_tests PRIVATE P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}")
if(TARGET 3ds2gltf)
  target_compile_definitions(gltf_tests PRIVATE P3DS_3DS2GLTF_EXE="$<TARGET_FILE:3ds2gltf>")
  add_dependencies(gltf_tests 3ds2gltf)
endif()
gtest_discover_tests(gltf_tests DISCOVERY_TIMEOUT 60)

# Fixture writer for the node checks.
add_executable(gltf_make_fixtures make_fixtures.cpp)
target_link_libraries(gltf_make_fixtures PRIVATE p3ds::writer3ds p3ds::reader p3ds::warnings)

if(TARGET 3ds2gltf)
  find_program(P3DS_NODE node)
  add_test(NAME gltf_validator_and_three
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.sh $<TARGET_FILE:3ds2gltf>
                   $<TARGET_FILE:gltf_make_fixtures> ${P3DS_CORPUS_DIR} ${PROJECT_SOURCE_DIR}/tests/js
                   ${CMAKE_CURRENT_BINARY_DIR}/node_check)
  set_tests_properties(gltf_validator_and_three PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
