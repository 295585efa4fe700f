# The installed package: hosts built out of the tree against a temporary `cmake --install`.
add_test(NAME install.hosts_build_against_the_installed_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}" ${ARPLAN_BUILD_SIM})
set_tests_properties(install.hosts_build_against_the_installed_package PROPERTIES
                     PASS_REGULAR_EXPRESSION "all install checks passed" TIMEOUT 300)
