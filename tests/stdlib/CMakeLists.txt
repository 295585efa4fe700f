# Unit tests of the built-in library (stdlib/): each native's behaviour and its errors.
file(GLOB STDLIB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(stdlib_tests ${STDLIB_TEST_SOURCES})
target_link_libraries(stdlib_tests PRIVATE arplan_interpreter arplan_runtime arplan_stdlib GTest::gtest_main)
target_include_directories(stdlib_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(stdlib_tests DISCOVERY_TIMEOUT 60)
