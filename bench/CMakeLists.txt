# Benchmark programs built with the project (the script-driven ones need only rpl).
add_subdirectory(learning)
if(ARPLAN_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(plans)
  add_subdirectory(learn)
  add_subdirectory(planner)
  add_subdirectory(soak)
endif()
