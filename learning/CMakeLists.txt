# Layer 5: learning ARPLACEs. The online half (a GSM file in, an ARPLACE map out) needs only
# Eigen and nlohmann-json, so it builds without the simulator, as a real robot would use it.
find_package(Eigen3 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

add_library(arplan_arplace STATIC
  arplace.cpp
  atomic_file.cpp
  coverage_grid.cpp
  geometry.cpp
  gsm.cpp
  gsm_file.cpp
  map_merging.cpp
  pose_convolution.cpp
  probability_map.cpp
)
set_target_properties(arplan_arplace PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(arplan_arplace PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_arplace PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)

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
                      arplan_runtime)
