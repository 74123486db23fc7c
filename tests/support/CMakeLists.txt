# Checks shared by several modules' tests (header-only): #include "support/<name>.h".
add_library(p3ds_test_support INTERFACE)
target_include_directories(p3ds_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(p3ds_test_support INTERFACE p3ds::model GTest::gtest)
add_library(p3ds::test_support ALIAS p3ds_test_support)
