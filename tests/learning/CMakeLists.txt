# gtest suite of the online ARPLACE half; it links only arplan_arplace (Eigen and JSON).
add_executable(learning_tests
  arplace_test.cpp
  convolution_test.cpp
  coverage_grid_test.cpp
  experiment_statistics_test.cpp
  geometry_test.cpp
  gsm_file_test.cpp
  joint_distance_test.cpp
  merging_test.cpp
  online_api_example_test.cpp
  probability_map_test.cpp
)
target_link_libraries(learning_tests PRIVATE arplan_arplace GTest::gtest_main)
target_include_directories(learning_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(learning_tests DISCOVERY_TIMEOUT 60)
