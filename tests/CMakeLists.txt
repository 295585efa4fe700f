# Tests mirror the layers. Each subfolder registers its own executables with ctest.
foreach(dir runtime stdlib reader prolog sim conformance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
