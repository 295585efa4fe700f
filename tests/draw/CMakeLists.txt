# gtest suite of the drawing library: the files it writes, read back with Cairo.
add_executable(draw_tests plot_test.cpp colour_scale_test.cpp)
target_link_libraries(draw_tests PRIVATE arplan_draw PkgConfig::CAIRO GTest::gtest_main)
gtest_discover_tests(draw_tests DISCOVERY_TIMEOUT 60)
