# Layer 5: learning ARPLACEs.
find_package(Eigen3 CONFIG REQUIRED)

# ARPLACE in the plan language: the Lisp functions, the location resolver and the Prolog
# predicate optimized-action-location, over the online half (arplan_arplace). Never the
# simulator: a robot's plans use it without one.
set(ARPLACE_LISP_CPP ${CMAKE_CURRENT_BINARY_DIR}/arplace_lisp_source.cpp)
add_custom_command(
  OUTPUT ${ARPLACE_LISP_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/arplace.lisp
          -DOUTPUT=${ARPLACE_LISP_CPP} -DNAME=kArplaceLispSource
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arplace.lisp ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
  COMMENT "Embedding learning/arplace.lisp")
add_library(arplan_arplace_lisp STATIC
  arplace_lisp.cpp
  arplace_prolog.cpp
  place_query.cpp
  ${ARPLACE_LISP_CPP}
)
target_include_directories(arplan_arplace_lisp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_arplace_lisp PUBLIC arplan_arplace arplan_plans arplan_prolog
                      arplan_runtime Eigen3::Eigen)
