# Unit tests of the Prolog engine (reasoning/prolog/): semantics, errors, limits, native
# predicates. Every *_test.cpp here belongs to the one executable.
file(GLOB PROLOG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(prolog_tests ${PROLOG_TEST_SOURCES})
target_link_libraries(prolog_tests PRIVATE arplan_prolog arplan_interpreter GTest::gtest_main)
target_include_directories(prolog_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(prolog_tests DISCOVERY_TIMEOUT 60)
