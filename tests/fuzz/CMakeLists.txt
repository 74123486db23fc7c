# tests/fuzz: hostile input. See tests/fuzz/README.md.
#  - fuzz_tests (GoogleTest, CTest): in-process mutation test, crash regressions, paths/limits.
#  - fuzz_alloc_tests (GoogleTest, CTest): allocation bounds with a counting operator new
#    (its own binary, so the replaced operator new touches nothing else).
#  - fuzz_mutation_exec (CTest): mutants through the real phong3ds and 3ds2gltf executables.
#  - fuzz_reader / fuzz_dump / fuzz_scene_json: libFuzzer targets, only with -DP3DS_FUZZ=ON
#    (clang); run them with tests/fuzz/run_fuzz.sh.
if(NOT TARGET p3ds_reader)
  message(STATUS "tests/fuzz: p3ds_reader not there yet, skipped")
  return()
endif()

# Shared by the tests and the fuzz targets: the mutator, the invariants, the in-process
# pipelines of `phong3ds dump` / `3ds2gltf`, and the writer3ds fixtures. Pipeline stages whose
# module exists are compiled in (P3DS_FUZZ_HAVE_<MODULE>).
add_library(p3ds_fuzz_support STATIC mutate.cpp invariants.cpp pipeline.cpp)
target_include_directories(p3ds_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(p3ds_fuzz_support PUBLIC p3ds::reader glm::glm PRIVATE p3ds::warnings)
foreach(m scene model schema gltf)
  if(TARGET p3ds_${m})
    string(TOUPPER ${m} M)
    target_compile_definitions(p3ds_fuzz_support PUBLIC P3DS_FUZZ_HAVE_${M}=1)
    target_link_libraries(p3ds_fuzz_support PUBLIC p3ds_${m})
  endif()
endforeach()
if(TARGET p3ds_writer3ds)
  target_sources(p3ds_fuzz_support PRIVATE seeds.cpp)
  target_link_libraries(p3ds_fuzz_support PUBLIC p3ds::writer3ds)
else()
  message(STATUS "tests/fuzz: p3ds_writer3ds missing, tests skipped")
  return()
endif()

set(P3DS_FUZZ_DEFS
  P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}"
  P3DS_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions")

add_executable(fuzz_tests mutation_test.cpp regression_test.cpp)
target_compile_definitions(fuzz_tests PRIVATE ${P3DS_FUZZ_DEFS})
target_link_libraries(fuzz_tests PRIVATE p3ds_fuzz_support p3ds::core GTest::gtest GTest::gtest_main p3ds::warnings)
gtest_discover_tests(fuzz_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(fuzz_alloc_tests alloc_test.cpp)
target_link_libraries(fuzz_alloc_tests PRIVATE p3ds::reader GTest::gtest GTest::gtest_main p3ds::warnings)
gtest_discover_tests(fuzz_alloc_tests DISCOVERY_TIMEOUT 60)

if(P3DS_FUZZ)
  foreach(t reader)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE p3ds_fuzz_support p3ds::warnings)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
