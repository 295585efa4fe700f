# The plan layer's performance figures: a plain timing program, separate from the tests.
add_executable(plans_bench plans_bench.cpp)
target_link_libraries(plans_bench PRIVATE arplan_sim arplan_plans)
target_compile_definitions(plans_bench PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
