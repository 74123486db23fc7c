# import_tests: raw .3ds → canonical material (import/material.h), on raw structures built in
# the tests.
file(GLOB P3DS_IMPORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(import_tests ${P3DS_IMPORT_TESTS})
target_link_libraries(import_tests PRIVATE p3ds::import p3ds::test_main p3ds::warnings)
gtest_discover_tests(import_tests DISCOVERY_TIMEOUT 60)
