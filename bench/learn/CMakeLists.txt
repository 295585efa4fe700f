# The offline learning pipeline's figures, each beside a peer measured in the same run.
add_executable(learn_bench learn_bench.cpp)
target_link_libraries(learn_bench PRIVATE arplan_learning_offline)
target_compile_definitions(learn_bench PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
