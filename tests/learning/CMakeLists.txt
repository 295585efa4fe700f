# gtest suites of the learning layer.
if(ARPLAN_BUILD_SIM)
  # The offline half: contours, the PDM, the experience CSV and a small real learning run.
  add_executable(learning_offline_tests
    marching_squares_test.cpp
    point_distribution_model_test.cpp
    experience_csv_test.cpp
    gsm_learning_test.cpp
  )
  target_link_libraries(learning_offline_tests PRIVATE arplan_learning_offline GTest::gtest_main)
  target_compile_definitions(learning_offline_tests PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(learning_offline_tests DISCOVERY_TIMEOUT 60)
endif()
