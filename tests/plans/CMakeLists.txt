# Unit tests of the plan layer (plans/). Every *_test.cpp here belongs to the one executable.
file(GLOB PLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT PLAN_TEST_SOURCES)
  return()
endif()
add_executable(plans_tests ${PLAN_TEST_SOURCES})
target_link_libraries(plans_tests PRIVATE arplan_plans GTest::gtest_main)
gtest_discover_tests(plans_tests DISCOVERY_TIMEOUT 60)
