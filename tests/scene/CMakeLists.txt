# scene_tests: scene JSON (scene_json_test.cpp) and .3ds → Scene (from3ds_test.cpp, the glTF
# helper's); every *_test.cpp here is part of it.
file(GLOB P3DS_SCENE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(scene_tests ${P3DS_SCENE_TESTS})
target_link_libraries(scene_tests PRIVATE p3ds::scene p3ds::reader p3ds::model p3ds::schema p3ds::writer3ds
                      p3ds::test_main p3ds::warnings nlohmann_json::nlohmann_json)
target_compile_definitions(scene_tests PRIVATE P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}")
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60)
