# gltf_tests: fixtures built with writer3ds, converted and checked by hand-derived values; the
# extras.phong round trip (fixtures + corpus). The Khronos validator and three.js checks run
# node over every fixture and corpus conversion (skipped without tests/js/node_modules, unless
# P3DS_REQUIRE_CORPUS). The 3ds2gltf command line is tested in tests/cli.
file(GLOB GLTF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gltf_tests ${GLTF_TEST_SOURCES})
target_link_libraries(gltf_tests PRIVATE p3ds::gltf p3ds::tracer p3ds::convert p3ds::writer3ds p3ds::reader p3ds::test_support p3ds::test_main p3ds::warnings)
target_compile_definitions(gltf_tests PRIVATE P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}")
gtest_discover_tests(gltf_tests DISCOVERY_TIMEOUT 60)

# Fixture writer for the node checks.
add_executable(gltf_make_fixtures make_fixtures.cpp)
target_link_libraries(gltf_make_fixtures PRIVATE p3ds::writer3ds p3ds::reader p3ds::warnings)

# The asset tree of texture_fixtures.h (images in BMP, TGA, TIFF, GIF, PNG, converted by 3ds2gltf).
add_executable(gltf_make_texture_fixtures make_texture_fixtures.cpp)
target_link_libraries(gltf_make_texture_fixtures PRIVATE p3ds::writer3ds p3ds::reader p3ds::image p3ds::warnings)
target_include_directories(gltf_make_texture_fixtures PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/

add_test(NAME gltf_validator_and_three
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.sh $<TARGET_FILE:3ds2gltf>
                 $<TARGET_FILE:gltf_make_fixtures> ${P3DS_CORPUS_DIR} ${PROJECT_SOURCE_DIR}/tests/js
                 ${CMAKE_CURRENT_BINARY_DIR}/node_check $<TARGET_FILE:gltf_make_texture_fixtures>)
set_tests_properties(gltf_validator_and_three PROPERTIES TIMEOUT 300)
p3ds_skip_return_code(gltf_validator_and_three)

# The three.js agreement (docs/GLTF.md §10): three.js r187 in headless Chromium
# (tests/js/look_render.mjs) against the tracer's glTF BRDF (phong3ds compare), per-pixel
# CIEDE2000 within the stated tolerance, on the constructed materials of make_look_fixtures and
# on corpus files. Skips (77) without node, chromium or puppeteer-core, or without the corpus,
# unless P3DS_REQUIRE_CORPUS (as CI builds).
add_executable(make_look_fixtures make_look_fixtures.cpp)
target_link_libraries(make_look_fixtures PRIVATE p3ds::writer3ds p3ds::reader p3ds::warnings)
add_test(NAME look_browser_agreement
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/js/run_node.sh ${PROJECT_SOURCE_DIR}/tests/js/look_agreement.mjs
                 --phong3ds $<TARGET_FILE:phong3ds> --gltf $<TARGET_FILE:3ds2gltf>
                 --fixtures $<TARGET_FILE:make_look_fixtures> --corpus ${P3DS_CORPUS_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/look_agreement)
set_tests_properties(look_browser_agreement PROPERTIES TIMEOUT 600 LABELS "browser;no_sanitize")
p3ds_skip_return_code(look_browser_agreement)
