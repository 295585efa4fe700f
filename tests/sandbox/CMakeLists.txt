# The sandbox across every library a host can install: declared file natives are refused, and
# a tripwire on libc's file calls catches any other native that touches a file.
add_executable(sandbox_tests sandbox_test.cpp file_system_tripwire.cpp)
target_link_libraries(sandbox_tests PRIVATE arplan_rpl_lisp GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(sandbox_tests PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(ARPLAN_BUILD_SIM)
  target_link_libraries(sandbox_tests PRIVATE arplan_sim)
  target_compile_definitions(sandbox_tests PRIVATE ARPLAN_WITH_SIM=1)
endif()
# The tripwire's libc functions must be the ones shared libraries (libstdc++, libpng) call.
set_target_properties(sandbox_tests PROPERTIES ENABLE_EXPORTS ON)
gtest_discover_tests(sandbox_tests DISCOVERY_TIMEOUT 60)
