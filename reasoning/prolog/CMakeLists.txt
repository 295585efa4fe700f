# Layer 2, the reasoning engine: a Prolog over Lisp terms. prolog.lisp (the fact-group macros
# and the library predicates written in Prolog) is compiled in as a string, like the prelude.
set(PROLOG_LISP_CPP ${CMAKE_CURRENT_BINARY_DIR}/prolog_lisp_source.cpp)
add_custom_command(
  OUTPUT ${PROLOG_LISP_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/prolog.lisp -DOUTPUT=${PROLOG_LISP_CPP}
          -DNAME=kPrologLispSource -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prolog.lisp ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
  COMMENT "Embedding prolog.lisp")
add_library(arplan_prolog STATIC
  arithmetic.cpp
  builtins.cpp
  clause.cpp
  database.cpp
  lisp_bindings.cpp
  machine.cpp
  native_predicates.cpp
  terms.cpp
  ${PROLOG_LISP_CPP}
)
target_link_libraries(arplan_prolog PUBLIC arplan_interpreter)
# The solver loop gains about 20% on nrev30 from -O3's inlining and unrolling.
target_compile_options(arplan_prolog PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O3>)
