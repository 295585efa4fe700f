# Layer 1, the built-in library: one source file per topic, plus the prelude embedded from
# prelude.lisp. Every .cpp here belongs to the library, so the list is globbed.
file(GLOB STDLIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(PRELUDE_CPP ${CMAKE_CURRENT_BINARY_DIR}/prelude_source.cpp)
add_custom_command(
  OUTPUT ${PRELUDE_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/prelude.lisp -DOUTPUT=${PRELUDE_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_prelude.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prelude.lisp ${CMAKE_CURRENT_SOURCE_DIR}/embed_prelude.cmake
  COMMENT "Embedding prelude.lisp")
add_library(arplan_stdlib STATIC ${STDLIB_SOURCES} ${PRELUDE_CPP})
target_link_libraries(arplan_stdlib PUBLIC arplan_runtime)
