# The planner's performance figure: a plain timing program, separate from the tests.
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE arplan_planner arplan_arplace_lisp arplan_sim arplan_interpreter)
target_compile_definitions(planner_bench PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
