file(GLOB P3DS_IMAGE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(image_tests ${P3DS_IMAGE_TESTS})
target_link_libraries(image_tests PRIVATE p3ds::image p3ds::texconv p3ds::test_support p3ds::test_main p3ds::warnings)
# The helper tests spawn the built p3ds-texconv (found in the build tree, texconv.h).
add_dependencies(image_tests p3ds-texconv)
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 60)
