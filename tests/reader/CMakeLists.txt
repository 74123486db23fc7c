# reader_tests: byte-exact fixtures built with writer3ds, malformed inputs, a truncation sweep,
# the differential test against lib3ds' readings of the corpus (skipped without the corpus) and
# phong3ds dump on the corpus.
file(GLOB READER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(reader_tests ${READER_TEST_SOURCES})
target_link_libraries(reader_tests PRIVATE p3ds::reader p3ds::writer3ds p3ds::import p3ds::schema nlohmann_json::nlohmann_json
                      p3ds::test_main p3ds::warnings)
target_compile_definitions(reader_tests PRIVATE P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}")
add_dependencies(reader_tests p3ds_samples)
target_compile_definitions(reader_tests PRIVATE P3DS_SAMPLES_DIR="${CMAKE_BINARY_DIR}/samples")
# The dump tests run the built program (no build dependency: phong3ds links every module, and
# the reader's tests must not wait for them); they skip when it is not built yet.
target_compile_definitions(reader_tests PRIVATE P3DS_PHONG3DS_EXE="$<TARGET_FILE:phong3ds>")
gtest_discover_tests(reader_tests DISCOVERY_TIMEOUT 60)

if(P3DS_BENCH)
  add_executable(bench_reader bench_reader.cpp)
  target_link_libraries(bench_reader PRIVATE p3ds::bench_inputs p3ds::reader benchmark::benchmark p3ds::warnings)
endif()
