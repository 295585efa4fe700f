# Every tests/conformance/*.rpl is one ctest: run by rpl and checked by check.sh against the
# expectations written in the file itself. A program with the line `;; needs: the simulator`
# projects plans, so it is left out of a build without the simulator.
file(GLOB CONFORMANCE_PROGRAMS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.rpl)
foreach(program ${CONFORMANCE_PROGRAMS})
  get_filename_component(name ${program} NAME_WE)
  file(STRINGS ${program} needs_sim REGEX "^;; needs: the simulator$")
  if(needs_sim AND NOT ARPLAN_BUILD_SIM)
    continue()
  endif()
  add_test(NAME conformance.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check.sh $<TARGET_FILE:rpl> ${program})
  set_tests_properties(conformance.${name} PROPERTIES LABELS conformance)
endforeach()
