# cli_tests: the two programs as a user runs them (docs/CLI.md) — 3ds2gltf (3ds2gltf_test.cpp:
# usage, exit codes, tree mode, texture paths; 3ds2gltf_textures_test.cpp: texture lookup and
# conversion on an asset tree) and phong3ds render / swatch (phong3ds_test.cpp:
# exit codes, outputs and their metadata, the start-up without OpenImageIO).
file(GLOB P3DS_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT P3DS_BENCH)  # phong3ds bench look's tests need the benchmarks
  list(FILTER P3DS_CLI_TESTS EXCLUDE REGEX "phong3ds_bench_look_test\\.cpp$")
endif()
add_executable(cli_tests ${P3DS_CLI_TESTS})
target_link_libraries(cli_tests PRIVATE p3ds::cli p3ds::image p3ds::writer3ds p3ds::reader p3ds::core p3ds::test_main
                      nlohmann_json::nlohmann_json p3ds::warnings)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # gltf/fixtures.h
target_compile_definitions(cli_tests PRIVATE P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}"
                           P3DS_3DS2GLTF_EXE="$<TARGET_FILE:3ds2gltf>" P3DS_PHONG3DS_EXE="$<TARGET_FILE:phong3ds>")
add_dependencies(cli_tests 3ds2gltf phong3ds)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
