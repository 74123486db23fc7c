# One GoogleTest binary per module (tests/<module>/), all registered with CTest, plus the shell
# and Node checks (glTF validator, three.js, headless Chromium) and the fuzzers.
#
# Tests that need something outside the repository (../shared/corpus, tests/js/node_modules,
# chromium, rsvg-convert) skip with a message when it is absent — unless P3DS_REQUIRE_CORPUS is
# ON (scripts/test.sh sets it): then a skip is a failure. GoogleTest binaries link
# p3ds::test_main (support/test_main.cpp), which turns GTEST_SKIP into a failure; shell checks
# exit 77 to skip, which CTest counts as a skip only through p3ds_skip_return_code().
include(GoogleTest)
set(P3DS_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "Real .3ds corpus (optional unless P3DS_REQUIRE_CORPUS)")

# Exit code 77 of TEST means "skipped" — when skipping is allowed.
function(p3ds_skip_return_code test)
  if(NOT P3DS_REQUIRE_CORPUS)
    set_tests_properties(${test} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endfunction()

set(P3DS_TEST_DIRS support core reader model import keyframer schema scene image tracer gltf pbrfit viewer figures bench cli fuzz)
foreach(dir ${P3DS_TEST_DIRS})
  add_subdirectory(${dir})
endforeach()

# Every GoogleTest binary must use p3ds::test_main, or its skips would pass under
# P3DS_REQUIRE_CORPUS; under that switch no test may declare a way to be skipped.
foreach(dir ${P3DS_TEST_DIRS})
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(libs ${t} LINK_LIBRARIES)
    if(libs AND ("GTest::gtest_main" IN_LIST libs OR "GTest::Main" IN_LIST libs))
      message(FATAL_ERROR "tests/${dir}: ${t} links GTest::gtest_main; link p3ds::test_main instead (skip-is-failure)")
    endif()
  endforeach()
  if(P3DS_REQUIRE_CORPUS)
    get_property(dir_tests DIRECTORY ${dir} PROPERTY TESTS)
    foreach(t ${dir_tests})
      get_test_property(${t} SKIP_RETURN_CODE code)
      get_test_property(${t} SKIP_REGULAR_EXPRESSION skip_re)
      if(code OR skip_re)
        message(FATAL_ERROR "tests/${dir}: test ${t} can be skipped, but P3DS_REQUIRE_CORPUS is ON")
      endif()
    endforeach()
  endif()
endforeach()

# The include layering (cmake/layering.txt, drawn in docs/ARCHITECTURE.md).
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering PROPERTIES TIMEOUT 60)
