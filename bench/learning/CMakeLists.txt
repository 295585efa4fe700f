# The online ARPLACE half's figures: a plain timing program, separate from the tests. It needs
# no simulator, so it builds with ARPLAN_BUILD_SIM=OFF too.
add_executable(arplace_bench arplace_bench.cpp)
target_link_libraries(arplace_bench PRIVATE arplan_arplace)
# The per-cell point-in-polygon peer and the synthetic GSM live with the tests.
target_include_directories(arplace_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/learning)
