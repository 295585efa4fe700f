# Layer 6, reasoning/planner: behaviour flaws over hand-built and saved traces, transformation
# rules on a plan that needs no world.
add_executable(planner_tests flaws_test.cpp rules_test.cpp)
target_link_libraries(planner_tests PRIVATE arplan_planner arplan_arplace_lisp arplan_interpreter GTest::gtest_main)
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)
