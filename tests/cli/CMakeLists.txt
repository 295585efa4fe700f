# The rpl program's command line: exit statuses, -e, and running a file in the sandbox. Each
# single-command test runs through expect_exit.sh, which checks the exact exit status as well
# as the output.
set(expect_exit ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
add_test(NAME cli.eval_prints_value
         COMMAND ${expect_exit} 0 "^\\(0 1 4 9 16\\)$" $<TARGET_FILE:rpl>
                 -e "(loop for i below 5 collect (* i i))")

add_test(NAME cli.usage_error_exits_2 COMMAND ${expect_exit} 2 "" $<TARGET_FILE:rpl> --no-such-flag)
add_test(NAME cli.usage_error_names_the_flag
         COMMAND ${expect_exit} 2 "unknown option --no-such-flag" $<TARGET_FILE:rpl> --no-such-flag)

add_test(NAME cli.sandbox_runs_the_named_file
         COMMAND ${expect_exit} 0 "recovered: no cup named cup-9 on the table" $<TARGET_FILE:rpl>
                 --sandbox ${PROJECT_SOURCE_DIR}/examples/first-steps.rpl)

add_test(NAME cli.sandbox_keeps_lisp_from_files
         COMMAND ${expect_exit} 1 "file access is disabled" $<TARGET_FILE:rpl> --sandbox
                 -e "(load \"/etc/hostname\")")

add_test(NAME cli.sandbox_refuses_every_file_native
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sandbox.sh $<TARGET_FILE:rpl>
                 ${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl)
set_tests_properties(cli.sandbox_refuses_every_file_native PROPERTIES
                     PASS_REGULAR_EXPRESSION "all rpl sandbox checks passed")

# An error inside the plan layer's Lisp, called from -e, is reported first at the -e form.
add_test(NAME cli.library_error_names_the_eval_form
         COMMAND ${expect_exit} 1 "^-e:1:1: error: make-designator: the class 1 is not a symbol$"
                 $<TARGET_FILE:rpl> -e "(make-designator 1 nil)")

# The planner's Lisp loads on first need, not at start-up (reasoning/planner/README.md).
add_test(NAME cli.planner_lisp_loads_on_first_need
         COMMAND ${expect_exit} 0 "^nil$" $<TARGET_FILE:rpl> -e "(boundp '%*flaw-classes*)")
add_test(NAME cli.planner_lisp_loads_for_find_flaws
         COMMAND ${expect_exit} 0 "^t$" $<TARGET_FILE:rpl>
                 -e "(progn (find-flaws) (boundp '%*flaw-classes*))")

add_test(NAME cli.step_budget_flag
         COMMAND ${expect_exit} 1 "step budget exhausted" $<TARGET_FILE:rpl> --max-steps 1000
                 -e "(loop)")

if(ARPLAN_BUILD_SIM)
  add_test(NAME cli.sim_commands
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim_commands.sh $<TARGET_FILE:rpl>
                   ${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl)
  set_tests_properties(cli.sim_commands PROPERTIES PASS_REGULAR_EXPRESSION "all rpl sim checks passed")
  add_test(NAME cli.experiment_command
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment_command.sh $<TARGET_FILE:rpl>)
  set_tests_properties(cli.experiment_command PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl experiment checks passed")
  add_test(NAME cli.two_cups_experiment
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_cups_experiment.sh $<TARGET_FILE:rpl>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.two_cups_experiment PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl two-cups checks passed")
  add_test(NAME cli.learn_command
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/learn_command.sh $<TARGET_FILE:rpl>
                   ${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl)
  set_tests_properties(cli.learn_command PROPERTIES PASS_REGULAR_EXPRESSION "all rpl learn checks passed")
endif()

if(ARPLAN_BUILD_SIM)
  add_test(NAME cli.plan_commands
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plan_commands.sh $<TARGET_FILE:rpl> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.plan_commands PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl plan command checks passed")
  add_test(NAME cli.flaws_command
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flaws_command.sh $<TARGET_FILE:rpl> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.flaws_command PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl flaws checks passed")
  add_test(NAME cli.planner_command
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/planner_command.sh $<TARGET_FILE:rpl> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.planner_command PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl plan \\(planner\\) checks passed")
endif()

if(ARPLAN_BUILD_SIM)
  # Outputs written where they cannot be: a missing directory, ENOTDIR, a full disk (ulimit -f).
  add_test(NAME cli.output_faults
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_faults.sh $<TARGET_FILE:rpl> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.output_faults PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl output fault checks passed")
  # SIGINT to the REPL during a long projection, then the next plan.
  add_test(NAME cli.repl_interrupt
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/repl_interrupt.sh $<TARGET_FILE:rpl> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.repl_interrupt PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl REPL interrupt checks passed" TIMEOUT 60)
  add_test(NAME cli.arplace_command
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/arplace_command.sh $<TARGET_FILE:rpl> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.arplace_command PROPERTIES PASS_REGULAR_EXPRESSION
                       "all rpl arplace checks passed")
endif()
