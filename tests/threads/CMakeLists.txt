# Several interpreters projecting plans at once, one per thread: each trace must be the one the
# same run gives alone. `./dev tsan` runs this suite under ThreadSanitizer as well.
add_executable(threads_tests threads_test.cpp prolog_counter_test.cpp)
target_link_libraries(threads_tests PRIVATE arplan_rpl_lisp arplan_sim GTest::gtest_main)
target_compile_definitions(threads_tests PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(threads_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS threads)
