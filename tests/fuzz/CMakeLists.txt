# The reset that the eval and plan fuzz harnesses rely on, tested in the ordinary build.
add_executable(fuzz_reuse_tests reusable_interpreter_test.cpp
                                ${PROJECT_SOURCE_DIR}/fuzz/reusable_interpreter.cpp)
target_link_libraries(fuzz_reuse_tests PRIVATE arplan_plans GTest::gtest_main)
gtest_discover_tests(fuzz_reuse_tests DISCOVERY_TIMEOUT 60)
