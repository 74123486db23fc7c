# Not built with -DP3DS_BENCH=OFF (no bench code at all).
if(NOT P3DS_BENCH)
  return()
endif()
# bench_tests: the benchmark's error metrics, tables and plots (bench/metrics.h,
# bench/svg_plot.h). Fast (< 10 s).
# make_scale_inputs: the inputs of bench_scale.sh (the 100 MB file and the 10,000-file tree),
# written by writer3ds.
add_executable(make_scale_inputs make_scale_inputs.cpp)
target_link_libraries(make_scale_inputs PRIVATE p3ds::bench_inputs p3ds::writer3ds p3ds::warnings)
file(GLOB P3DS_BENCH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(bench_tests ${P3DS_BENCH_TESTS})
target_link_libraries(bench_tests PRIVATE p3ds::bench p3ds::tracer p3ds::image p3ds::test_main p3ds::warnings)
gtest_discover_tests(bench_tests DISCOVERY_TIMEOUT 60)

# bench_look.sh end to end on the constructed materials (docs/GLTF.md §10): conversions, three.js
# in headless Chromium, phong3ds bench look. Skips (77) without node, chromium, puppeteer-core
# or assimp, unless P3DS_REQUIRE_CORPUS (as CI builds).
add_test(NAME look_browser_bench
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench_look_test.sh $<TARGET_FILE:make_look_fixtures>
                 ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/look_bench)
set_tests_properties(look_browser_bench PROPERTIES TIMEOUT 600 LABELS "browser;no_sanitize")
p3ds_skip_return_code(look_browser_bench)
