# core_tests: the standard-library-only utilities every module uses — diagnostic lines, texture
# name lookup (as written, case-insensitive, 8.3, and the refusals), whole-or-nothing files, the
# worker pool.
file(GLOB P3DS_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(core_tests ${P3DS_CORE_TESTS})
target_link_libraries(core_tests PRIVATE p3ds::core p3ds::test_main p3ds::warnings)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
