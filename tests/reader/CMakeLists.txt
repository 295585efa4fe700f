add_executable(reader_tests reader_test.cpp printer_test.cpp format_test.cpp io_test.cpp)
target_link_libraries(reader_tests PRIVATE arplan_interpreter arplan_runtime arplan_stdlib GTest::gtest_main)
target_include_directories(reader_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(reader_tests DISCOVERY_TIMEOUT 60)
