# A host of the embedding API. Built in the tree, or on its own against an installed ARPlan:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/where/arplan/is/installed
cmake_minimum_required(VERSION 3.25)
project(arplan_embed_example LANGUAGES CXX)
if(PROJECT_IS_TOP_LEVEL)
  find_package(arplan CONFIG REQUIRED)
endif()
add_executable(embed_example embed.cpp)
target_link_libraries(embed_example PRIVATE arplan::interpreter)
