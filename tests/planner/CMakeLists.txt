# Layer 6, reasoning/planner: behaviour flaws over hand-built and saved traces, transformation
# rules on a plan that needs no world.
find_package(nlohmann_json CONFIG REQUIRED)
add_executable(planner_tests flaws_test.cpp rules_test.cpp)
target_link_libraries(planner_tests PRIVATE arplan_planner arplan_arplace_lisp arplan_interpreter GTest::gtest_main
                      nlohmann_json::nlohmann_json)
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)

# The planning loop and its parts, projecting in the kitchen.
if(ARPLAN_BUILD_SIM)
  add_executable(planner_projection_tests planning_test.cpp)
  target_link_libraries(planner_projection_tests PRIVATE arplan_planner arplan_arplace_lisp arplan_sim
                        arplan_interpreter GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(planner_projection_tests PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(planner_projection_tests DISCOVERY_TIMEOUT 60)
endif()
