# tests/fuzz: hostile input. See tests/fuzz/README.md.
#  - fuzz_tests (GoogleTest, CTest): in-process mutation test, crash regressions, paths/limits.
#  - fuzz_alloc_tests (GoogleTest, CTest): allocation bounds with a counting operator new
#    (its own binary, so the replaced operator new touches nothing else).
#  - fuzz_mutation_exec (CTest): mutants through the real phong3ds and 3ds2gltf executables.
#  - fuzz_reader / fuzz_dump / fuzz_scene_json: libFuzzer targets, only with -DP3DS_FUZZ=ON
#    (clang); run them with tests/fuzz/run_fuzz.sh.
# Shared by the tests and the fuzz targets: the mutator, the invariants, the in-process
# pipelines of `phong3ds dump` / `3ds2gltf`, and the writer3ds fixtures.
add_library(p3ds_fuzz_support STATIC mutate.cpp invariants.cpp pipeline.cpp proc.cpp seeds.cpp)
target_include_directories(p3ds_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(p3ds_fuzz_support PUBLIC p3ds::reader p3ds::writer3ds p3ds::scene p3ds::model p3ds::schema
                      p3ds::gltf p3ds::convert glm::glm PRIVATE p3ds::warnings)

set(P3DS_FUZZ_DEFS
  P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}"
  P3DS_FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions")

add_executable(fuzz_tests mutation_test.cpp regression_test.cpp)
target_compile_definitions(fuzz_tests PRIVATE ${P3DS_FUZZ_DEFS})
target_link_libraries(fuzz_tests PRIVATE p3ds_fuzz_support p3ds::core p3ds::test_main p3ds::warnings)
gtest_discover_tests(fuzz_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(fuzz_alloc_tests alloc_test.cpp)
target_link_libraries(fuzz_alloc_tests PRIVATE p3ds::reader p3ds::image p3ds::test_main p3ds::warnings)
gtest_discover_tests(fuzz_alloc_tests DISCOVERY_TIMEOUT 60)

# Mutants through the real executables. 600 runs cost ~10 s in a release build; the in-process
# half (fuzz_tests, 12 000 mutants) brings the total above 10 000 mutants per CI run.
set(P3DS_MUTATION_EXEC_COUNT 600 CACHE STRING "Mutants run through phong3ds dump / 3ds2gltf by fuzz.mutation_exec")
add_executable(fuzz_mutation_exec mutation_exec.cpp)
target_link_libraries(fuzz_mutation_exec PRIVATE p3ds_fuzz_support nlohmann_json::nlohmann_json p3ds::warnings)
add_test(NAME fuzz.mutation_exec
         COMMAND fuzz_mutation_exec --phong3ds $<TARGET_FILE:phong3ds> --3ds2gltf $<TARGET_FILE:3ds2gltf>
                 --corpus ${P3DS_CORPUS_DIR} --count ${P3DS_MUTATION_EXEC_COUNT}
                 --seed 1 --timeout 10 --max-stderr-lines 20)
set_tests_properties(fuzz.mutation_exec PROPERTIES TIMEOUT 900 LABELS mutation)

# Paths, outputs and limits through the real programs (hardening_test.cpp).
add_executable(fuzz_hardening_tests hardening_test.cpp)
target_link_libraries(fuzz_hardening_tests PRIVATE p3ds_fuzz_support p3ds::core nlohmann_json::nlohmann_json
                      p3ds::test_main p3ds::warnings)
target_compile_definitions(fuzz_hardening_tests PRIVATE P3DS_3DS2GLTF_EXE="$<TARGET_FILE:3ds2gltf>"
                           P3DS_PHONG3DS_EXE="$<TARGET_FILE:phong3ds>")
add_dependencies(fuzz_hardening_tests 3ds2gltf phong3ds)
gtest_discover_tests(fuzz_hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The writer3ds fixtures as files, to seed the fuzzers (run_fuzz.sh).
add_executable(make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(make_fuzz_seeds PRIVATE p3ds_fuzz_support p3ds::warnings)

# libFuzzer targets. The whole project is compiled with -fsanitize=fuzzer-no-link,address,
# undefined when P3DS_FUZZ is ON (cmake/Sanitizers.cmake); only these link libFuzzer's main.
# fuzz_all builds every target and writes their names to fuzz_targets.txt (name, dictionary, seed kind) for run_fuzz.sh.
if(P3DS_FUZZ)
  set(P3DS_FUZZ_TARGETS reader dump gltf scene_json)
  set(list_text "")
  foreach(t ${P3DS_FUZZ_TARGETS})
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE p3ds_fuzz_support p3ds::warnings)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    if(t STREQUAL "scene_json")
      string(APPEND list_text "fuzz_${t} scene.dict json\n")
    else()
      string(APPEND list_text "fuzz_${t} 3ds.dict 3ds\n")
    endif()
  endforeach()
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.txt CONTENT "${list_text}")
  list(TRANSFORM P3DS_FUZZ_TARGETS PREPEND fuzz_)
  add_custom_target(fuzz_all DEPENDS ${P3DS_FUZZ_TARGETS} make_fuzz_seeds)
endif()
