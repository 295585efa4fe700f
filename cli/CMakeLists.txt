# Layer 7: the rpl program. arplan_rpl_lisp is what each of its interpreters can call, a library
# of its own so that tests/sandbox probes the same natives.
add_library(arplan_rpl_lisp STATIC rpl_lisp.cpp sim_loader.cpp)
target_link_libraries(arplan_rpl_lisp PUBLIC arplan_interpreter arplan_prolog arplan_plans
                      arplan_arplace_lisp arplan_planner PRIVATE ${CMAKE_DL_LIBS})
add_executable(rpl
  arplace_command.cpp
  flaws_command.cpp
  plan_command.cpp
  golden_test_command.cpp
  main.cpp
  projection.cpp
  repl.cpp
  run_command.cpp
  text_diff.cpp
  trace_command.cpp
)
# The simulator module resolves the runtime's symbols against rpl itself (sim/sim_module.hpp).
set_target_properties(rpl PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(rpl PRIVATE arplan_rpl_lisp arplan_interpreter arplan_prolog arplan_plans)
find_path(EDITLINE_INCLUDE editline/readline.h REQUIRED)
find_library(EDITLINE_LIBRARY edit REQUIRED)
target_include_directories(rpl PRIVATE ${EDITLINE_INCLUDE})
target_link_libraries(rpl PRIVATE ${EDITLINE_LIBRARY})
target_link_libraries(rpl PRIVATE ${CMAKE_DL_LIBS})
# `rpl arplace --png` draws through the pictures module, so rpl itself links no Cairo.
add_dependencies(rpl arplan_pictures_module)
if(ARPLAN_BUILD_SIM)
  add_dependencies(rpl arplan_sim_module arplan_learn_module)
  # World files for `rpl arplace --world`: plain parsing, no simulator (sim/CMakeLists.txt).
  # and their tables seen as the online half's geometry (the learning module compiles it too).
  target_link_libraries(rpl PRIVATE arplan_world)
  target_sources(rpl PRIVATE ${PROJECT_SOURCE_DIR}/learning/sim_geometry.cpp)
  target_compile_definitions(rpl PRIVATE ARPLAN_HAVE_WORLD_FILES=1)
  # `rpl experiment two-cups` (the planner's experiment, so here in layer 7 rather than in the
  # learning module), with its default world and plan compiled in so it runs from any folder.
  set(TWO_CUPS_WORLD_CPP ${CMAKE_CURRENT_BINARY_DIR}/two_cups_world_text.cpp)
  set(TWO_CUPS_PLAN_CPP ${CMAKE_CURRENT_BINARY_DIR}/two_cups_plan_text.cpp)
  add_custom_command(
    OUTPUT ${TWO_CUPS_WORLD_CPP}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl
            -DOUTPUT=${TWO_CUPS_WORLD_CPP} -DNAME=kTwoCupsWorld
            -P ${PROJECT_SOURCE_DIR}/learning/embed_lisp.cmake
    DEPENDS ${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl
            ${PROJECT_SOURCE_DIR}/learning/embed_lisp.cmake
    COMMENT "Embedding the two-cup experiment's world")
  add_custom_command(
    OUTPUT ${TWO_CUPS_PLAN_CPP}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/examples/pick-two-cups.rpl
            -DOUTPUT=${TWO_CUPS_PLAN_CPP} -DNAME=kTwoCupsPlan
            -P ${PROJECT_SOURCE_DIR}/learning/embed_lisp.cmake
    DEPENDS ${PROJECT_SOURCE_DIR}/examples/pick-two-cups.rpl
            ${PROJECT_SOURCE_DIR}/learning/embed_lisp.cmake
    COMMENT "Embedding the two-cup experiment's plan")
  target_sources(rpl PRIVATE two_cups_command.cpp two_cups_experiment.cpp
                 ${PROJECT_SOURCE_DIR}/sim/progress_bar.cpp ${TWO_CUPS_WORLD_CPP}
                 ${TWO_CUPS_PLAN_CPP})
  find_package(Threads REQUIRED)
  target_link_libraries(rpl PRIVATE Threads::Threads)
endif()
