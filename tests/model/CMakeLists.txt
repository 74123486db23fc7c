file(GLOB P3DS_MODEL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(model_tests ${P3DS_MODEL_TEST_SOURCES})
# libpng reads the UVTransformTest reference renders (tests only; the model library stays std + GLM).
target_link_libraries(model_tests PRIVATE p3ds::model p3ds::import p3ds::reader p3ds::test_main PNG::PNG p3ds::warnings)
target_compile_definitions(model_tests PRIVATE P3DS_CORPUS_DIR="${P3DS_CORPUS_DIR}")
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)
