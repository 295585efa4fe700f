# The soak's short version: the benchmark's workloads and checks (bench/soak/) at lengths that
# run in seconds.
add_executable(soak_tests soak_test.cpp)
target_link_libraries(soak_tests PRIVATE arplan_soak GTest::gtest_main)
target_compile_definitions(soak_tests PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(soak_tests DISCOVERY_TIMEOUT 60)
