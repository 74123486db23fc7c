# Shared by every module's tests.
#  - p3ds::test_support: checks and fixtures used by several binaries (header-only):
#    #include "support/<name>.h".
#  - p3ds::test_main: the main() every GoogleTest binary links instead of p3ds::test_main; with
#    P3DS_REQUIRE_CORPUS=ON a skipped test fails (test_main.cpp).
add_library(p3ds_test_support INTERFACE)
target_include_directories(p3ds_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(p3ds_test_support INTERFACE p3ds::model GTest::gtest)
add_library(p3ds::test_support ALIAS p3ds_test_support)

add_library(p3ds_test_main STATIC test_main.cpp)
target_link_libraries(p3ds_test_main PUBLIC GTest::gtest PRIVATE p3ds::warnings)
target_compile_definitions(p3ds_test_main PRIVATE P3DS_REQUIRE_ALL_TESTS=$<BOOL:${P3DS_REQUIRE_CORPUS}>)
add_library(p3ds::test_main ALIAS p3ds_test_main)
