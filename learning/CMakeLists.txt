# Layer 5: learning ARPLACEs. The online half (a GSM file in, an ARPLACE map out) needs only
# Eigen and nlohmann-json, so it builds without the simulator, as a real robot would use it.
find_package(Eigen3 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

add_library(arplan_arplace STATIC
  arplace.cpp
  atomic_file.cpp
  coverage_grid.cpp
  fixed_offset.cpp
  geometry.cpp
  gsm.cpp
  gsm_file.cpp
  joint_distance.cpp
  map_merging.cpp
  pose_convolution.cpp
  probability_map.cpp
  statistics.cpp
)
set_target_properties(arplan_arplace PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(arplan_arplace PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_arplace PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
