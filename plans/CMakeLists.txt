# Layer 3, the plan layer: tasks on fibers under a deterministic scheduler, fluents, failures,
# designators, goals, the task and code trees, and the execution trace with its predicates.
# Its Lisp half (plans/lisp/ and the plan library plans/library/) is compiled in as strings.
file(GLOB PLAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The core (lisp/NN-*.lisp, in prefix order), then the plan library (library/*.rpl) on top.
file(GLOB PLAN_LISP_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lisp/*.lisp)
list(SORT PLAN_LISP_FILES)
file(GLOB PLAN_LIBRARY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/library/*.rpl)
list(SORT PLAN_LIBRARY_FILES)
list(APPEND PLAN_LISP_FILES ${PLAN_LIBRARY_FILES})
string(JOIN "|" PLAN_LISP_LIST ${PLAN_LISP_FILES})  # a ;-list would split the shell command
set(PLAN_LISP_CPP ${CMAKE_CURRENT_BINARY_DIR}/plan_lisp_sources.cpp)
add_custom_command(
  OUTPUT ${PLAN_LISP_CPP}
  COMMAND ${CMAKE_COMMAND} "-DFILES=${PLAN_LISP_LIST}" -DOUTPUT=${PLAN_LISP_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp_files.cmake
  DEPENDS ${PLAN_LISP_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp_files.cmake
  COMMENT "Embedding plans/lisp/*.lisp"
  VERBATIM)

find_package(nlohmann_json CONFIG REQUIRED)
add_library(arplan_plans STATIC ${PLAN_SOURCES} ${PLAN_LISP_CPP})
target_include_directories(arplan_plans PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_plans PUBLIC arplan_interpreter arplan_prolog
                      PRIVATE nlohmann_json::nlohmann_json)
