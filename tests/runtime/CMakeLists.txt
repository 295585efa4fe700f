add_executable(runtime_tests
  fiber_test.cpp
  gc_test.cpp
  libraries_test.cpp
  limits_test.cpp
)
target_link_libraries(runtime_tests PRIVATE arplan_interpreter GTest::gtest_main)
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60)
