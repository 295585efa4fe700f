# ARPLACE in the plan language (learning/arplace_lisp.*): the Lisp functions, the location
# resolver and optimized-action-location, over hand-built GSMs whose maps are known.
add_executable(arplace_lisp_tests arplace_lisp_test.cpp arplace_prolog_test.cpp)
target_link_libraries(arplace_lisp_tests PRIVATE arplan_arplace_lisp arplan_interpreter
                      GTest::gtest_main)
target_include_directories(arplace_lisp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/learning)
gtest_discover_tests(arplace_lisp_tests DISCOVERY_TIMEOUT 60)
