# Layer 6, transformational planning. Its Lisp half (flaws, rules, the loop, the shipped flaw
# classes and rules) is compiled in as strings and loads on first need.
set(PLANNER_LISP_FILES behavior_flaws flaw_classes transformation_rules planning_loop planning_report
                       shipped_rules recovery_rules)
set(PLANNER_LISP_CPPS)
foreach(name IN LISTS PLANNER_LISP_FILES)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}_lisp_source.cpp)
  string(MAKE_C_IDENTIFIER "k_${name}_lisp_source" ident)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${name}.lisp -DOUTPUT=${out}
            -DNAME=${ident} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.lisp ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
    COMMENT "Embedding reasoning/planner/${name}.lisp")
  list(APPEND PLANNER_LISP_CPPS ${out})
endforeach()
add_library(arplan_planner STATIC behavior_flaws.cpp ${PLANNER_LISP_CPPS})
target_include_directories(arplan_planner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_planner PUBLIC arplan_plans arplan_prolog arplan_runtime)
