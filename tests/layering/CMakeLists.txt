# The layering of ../shared/DESIGN.md, checked on the sources: no include points up a floor.
add_test(NAME layering.includes_point_down
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/includes_point_down.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.includes_point_down PROPERTIES
                     PASS_REGULAR_EXPRESSION "every include points down")
