# figures_tests: what the paper says each figure shows, measured on rendered images (trends),
# the plot's data, the tables, the strip layout, the gallery, and one golden image per figure
# (golden/README.md: metric, and how scripts/update_goldens.sh rewrites them). Also the browser check of the gallery
# (tests/browser/check_gallery.sh), registered here because tests/CMakeLists.txt adds only the
# module test folders.
add_library(figures_test_support STATIC support.cpp)
target_link_libraries(figures_test_support PUBLIC p3ds::figures GTest::gtest PRIVATE p3ds::warnings)
target_compile_definitions(figures_test_support PUBLIC
  P3DS_FIGURES_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  P3DS_FIGURES_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples/figures")
add_executable(figures_tests
  test_plot.cpp test_layout.cpp test_tables.cpp test_gallery.cpp test_trends.cpp test_trends_fig8.cpp
  test_golden.cpp test_pipeline.cpp)
target_link_libraries(figures_tests PRIVATE figures_test_support p3ds::test_main p3ds::warnings)
# Writes the goldens; run only by scripts/update_goldens.sh (never by a test).
add_executable(figures_make_goldens make_goldens.cpp)
target_link_libraries(figures_make_goldens PRIVATE figures_test_support p3ds::warnings)
if(P3DS_SANITIZE)
  # These tests draw captions through OpenImageIO in-process (image/ plugin). At exit, with
  # OpenImageIO's worker threads alive, LeakSanitizer's stop-the-world tracer itself crashes
  # (signal 11, "LeakSanitizer has encountered a fatal error") after the test has passed: a
  # sanitizer failure, not a leak. Leak detection is off for this binary only; ASan and UBSan
  # stay on. Leaks in the figure code paths that do not involve OpenImageIO are still caught by
  # the other binaries (tracer, image) that exercise them.
  gtest_discover_tests(figures_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
else()
  gtest_discover_tests(figures_tests DISCOVERY_TIMEOUT 60)
endif()

# Browser check: make a quick gallery with the real program, then open it in headless Chromium.
# Skipped (exit 77) when chromium is not installed, unless P3DS_REQUIRE_CORPUS.
set(_gallery ${CMAKE_CURRENT_BINARY_DIR}/gallery)
add_test(NAME figures_gallery_make
         COMMAND phong3ds figures -o ${_gallery} --size 96 --spp 4 -q)
set_tests_properties(figures_gallery_make PROPERTIES FIXTURES_SETUP figures_gallery TIMEOUT 120)
add_test(NAME browser_check_gallery
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/browser/check_gallery.sh ${_gallery}
                 ${CMAKE_CURRENT_BINARY_DIR}/gallery_screenshot.png)
set_tests_properties(browser_check_gallery PROPERTIES FIXTURES_REQUIRED figures_gallery TIMEOUT 180)
p3ds_skip_return_code(browser_check_gallery)
