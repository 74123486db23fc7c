# keyframer_tests: the keyframer's evaluation against lib3ds 1.3 (Debian lib3ds-dev, linked by
# these tests only): synthetic tracks through both implementations' curves, and every corpus
# file lib3ds reads, compared by the world box of each mesh instance at four frames — once with
# lib3ds' keys through the model, once through the whole converter's glTF (nodes + animation).
find_path(LIB3DS_INCLUDE_DIR lib3ds/file.h)
find_library(LIB3DS_LIBRARY NAMES 3ds)
if(NOT LIB3DS_INCLUDE_DIR OR NOT LIB3DS_LIBRARY)
  message(FATAL_ERROR "keyframer_tests need lib3ds 1.3 (Debian lib3ds-dev, scripts/setup.sh)")
endif()
file(GLOB KEYFRAMER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(keyframer_tests ${KEYFRAMER_TEST_SOURCES})
target_include_directories(keyframer_tests SYSTEM PRIVATE ${LIB3DS_INCLUDE_DIR})
target_link_libraries(keyframer_tests PRIVATE p3ds::model p3ds::convert ${LIB3DS_LIBRARY} p3ds::test_support p3ds::test_main
                                              p3ds::warnings)
target_compile_definitions(keyframer_tests PRIVATE P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}"
                                                   P3DS_JS_DIR="${PROJECT_SOURCE_DIR}/tests/js")
gtest_discover_tests(keyframer_tests DISCOVERY_TIMEOUT 60)
