# A host that asks where to stand to grasp two cups, with the online ARPLACE alone (Eigen and
# the shipped models; no simulator). Built in the tree, or on its own against an installed ARPlan:
#   cmake -S examples/embed-arplace -B build-arplace -DCMAKE_PREFIX_PATH=/where/arplan/is/installed
cmake_minimum_required(VERSION 3.25)
project(arplan_embed_arplace_example LANGUAGES CXX)
if(PROJECT_IS_TOP_LEVEL)
  find_package(arplan CONFIG REQUIRED)
endif()
add_executable(embed_arplace_example embed_arplace.cpp)
target_link_libraries(embed_arplace_example PRIVATE arplan::arplace)
