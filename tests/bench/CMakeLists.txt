# bench_tests: the adaptive sampler's correctness (tracer/adaptive.h) and the benchmark's error
# metrics, tables and plots (bench/metrics.h, bench/svg_plot.h). Fast (< 10 s).
file(GLOB P3DS_BENCH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(bench_tests ${P3DS_BENCH_TESTS})
target_link_libraries(bench_tests PRIVATE p3ds::bench p3ds::tracer p3ds::image p3ds::test_main p3ds::warnings)
gtest_discover_tests(bench_tests DISCOVERY_TIMEOUT 60)
