# The simulator's performance figures: a plain timing program, separate from the tests.
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE arplan_sim)
target_compile_definitions(sim_bench PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
