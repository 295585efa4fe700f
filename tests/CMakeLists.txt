# Tests mirror the layers. Each subfolder registers its own executables with ctest.
set(test_dirs layering draw runtime embedding stdlib reader prolog plans sandbox cli install conformance
    learning arplace_lisp planner fuzz)
if(ARPLAN_BUILD_SIM)
  list(APPEND test_dirs sim golden threads soak)
endif()
foreach(dir ${test_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
