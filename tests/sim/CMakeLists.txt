# gtest suite of the simulator layer; every test is deterministic and the suite runs in seconds.
find_package(nlohmann_json CONFIG REQUIRED)
add_executable(sim_tests
  kinematics_test.cpp
  time_model_test.cpp
  world_file_test.cpp
  collision_test.cpp
  manipulation_test.cpp
  navigation_test.cpp
  perception_test.cpp
  scenario_test.cpp
  sweep_test.cpp
  map_render_test.cpp
  sim_command_test.cpp
  projection_test.cpp
  interruption_test.cpp
  projection_interruption_test.cpp
)
target_link_libraries(sim_tests PRIVATE arplan_sim PkgConfig::CAIRO GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(sim_tests PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/draw)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
