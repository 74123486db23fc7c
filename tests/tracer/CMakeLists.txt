file(GLOB P3DS_TRACER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(tracer_tests ${P3DS_TRACER_TESTS})
target_link_libraries(tracer_tests PRIVATE p3ds::tracer p3ds::image p3ds::model GTest::gtest_main p3ds::warnings)
gtest_discover_tests(tracer_tests DISCOVERY_TIMEOUT 60)
