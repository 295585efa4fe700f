# gtest suite of the online ARPLACE half; it links only arplan_arplace (Eigen and JSON).
add_executable(learning_tests
  arplace_test.cpp
  convolution_test.cpp
  coverage_grid_test.cpp
  geometry_test.cpp
  gsm_file_test.cpp
  joint_distance_test.cpp
  merging_test.cpp
  online_api_example_test.cpp
  probability_map_test.cpp
  t_test_test.cpp
)
target_link_libraries(learning_tests PRIVATE arplan_arplace GTest::gtest_main)
target_include_directories(learning_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(learning_tests DISCOVERY_TIMEOUT 60)

# The offline half: contours, the PDM, the experience CSV, `rpl learn`, a small real run, and
# the shipped models re-learned.
if(ARPLAN_BUILD_SIM)
  add_executable(learning_offline_tests
    marching_squares_test.cpp
    point_distribution_model_test.cpp
    experience_csv_test.cpp
    experiment_statistics_test.cpp
    pla4man_experiment_test.cpp
    gsm_learning_test.cpp
    learn_command_test.cpp
    shipped_models_test.cpp
  )
  target_link_libraries(learning_offline_tests PRIVATE arplan_learning_offline GTest::gtest_main)
  target_compile_definitions(learning_offline_tests PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(learning_offline_tests DISCOVERY_TIMEOUT 60)
endif()

# The learning layer's pictures, read back with Cairo; separate so the suite above stays
# Eigen and JSON only.
add_executable(learning_picture_tests
  arplace_picture_test.cpp
  boundary_picture_test.cpp
  mode_picture_test.cpp
  two_cups_plot_test.cpp
)
target_link_libraries(learning_picture_tests PRIVATE arplan_learning_pictures PkgConfig::CAIRO
  GTest::gtest_main)
target_include_directories(learning_picture_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/draw)
gtest_discover_tests(learning_picture_tests DISCOVERY_TIMEOUT 60)
