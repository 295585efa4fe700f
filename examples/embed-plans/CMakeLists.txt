# A host that runs plans against its own process module. Built in the tree, or on its own
# against an installed ARPlan:
#   cmake -S examples/embed-plans -B build-plans -DCMAKE_PREFIX_PATH=/where/arplan/is/installed
cmake_minimum_required(VERSION 3.25)
project(arplan_embed_plans_example LANGUAGES CXX)
if(PROJECT_IS_TOP_LEVEL)
  find_package(arplan CONFIG REQUIRED)
endif()
add_executable(embed_plans_example embed_plans.cpp)
target_link_libraries(embed_plans_example PRIVATE arplan::plans)
