# pbrfit_tests: the analytic swatch against the tracer's, the checked-in table against a re-fit
# of some of its cells, the objective's improvement over the formulas, and the interpolation.
file(GLOB PBRFIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(pbrfit_tests ${PBRFIT_TEST_SOURCES})
target_link_libraries(pbrfit_tests PRIVATE p3ds::pbrfit p3ds::tracer p3ds::test_main p3ds::warnings)
gtest_discover_tests(pbrfit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
