# The rpl program's command line: exit statuses, -e, and running a file in the sandbox.
add_test(NAME cli.eval_prints_value COMMAND rpl -e "(loop for i below 5 collect (* i i))")
set_tests_properties(cli.eval_prints_value PROPERTIES PASS_REGULAR_EXPRESSION "^\\(0 1 4 9 16\\)")

add_test(NAME cli.usage_error_exits_2 COMMAND rpl --no-such-flag)
set_tests_properties(cli.usage_error_exits_2 PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.usage_error_names_the_flag COMMAND rpl --no-such-flag)
set_tests_properties(cli.usage_error_names_the_flag PROPERTIES
                     PASS_REGULAR_EXPRESSION "unknown option --no-such-flag")

add_test(NAME cli.sandbox_runs_the_named_file
         COMMAND rpl --sandbox ${PROJECT_SOURCE_DIR}/examples/first-steps.rpl)
set_tests_properties(cli.sandbox_runs_the_named_file PROPERTIES
                     PASS_REGULAR_EXPRESSION "recovered: no cup named cup-9 on the table")

add_test(NAME cli.sandbox_keeps_lisp_from_files COMMAND rpl --sandbox -e "(load \"/etc/hostname\")")
set_tests_properties(cli.sandbox_keeps_lisp_from_files PROPERTIES
                     PASS_REGULAR_EXPRESSION "file access is disabled")

add_test(NAME cli.sandbox_refuses_every_file_native
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sandbox.sh $<TARGET_FILE:rpl>
                 ${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl)
set_tests_properties(cli.sandbox_refuses_every_file_native PROPERTIES
                     PASS_REGULAR_EXPRESSION "all rpl sandbox checks passed")

add_test(NAME cli.step_budget_flag COMMAND rpl --max-steps 1000 -e "(loop)")
set_tests_properties(cli.step_budget_flag PROPERTIES PASS_REGULAR_EXPRESSION "step budget exhausted")

if(ARPLAN_BUILD_SIM)
  add_test(NAME cli.sim_commands
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim_commands.sh $<TARGET_FILE:rpl>
                   ${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl)
  set_tests_properties(cli.sim_commands PROPERTIES PASS_REGULAR_EXPRESSION "all rpl sim checks passed")
endif()

if(ARPLAN_BUILD_SIM)
  add_test(NAME cli.plan_commands
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plan_commands.sh $<TARGET_FILE:rpl> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.plan_commands PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl plan command checks passed")
endif()
