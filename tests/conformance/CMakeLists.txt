# Every tests/conformance/*.rpl is one ctest: run by rpl and checked by check.sh against the
# expectations written in the file itself.
file(GLOB CONFORMANCE_PROGRAMS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.rpl)
foreach(program ${CONFORMANCE_PROGRAMS})
  get_filename_component(name ${program} NAME_WE)
  add_test(NAME conformance.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check.sh $<TARGET_FILE:rpl> ${program})
  set_tests_properties(conformance.${name} PROPERTIES LABELS conformance)
endforeach()
