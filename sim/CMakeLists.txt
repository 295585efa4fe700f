# Layer 4: the projection simulator (world model, robot kinematics, collisions, process modules).
# Simbody lives only in robot_kinematics.cpp and FCL only in collision_scene.cpp, so the rest of
# the layer compiles without their heavy headers.

find_package(Simbody CONFIG REQUIRED)
# Debian builds Simbody without NDEBUG; consumers must see the same class layout.
set_property(TARGET SimTKcommon APPEND PROPERTY INTERFACE_COMPILE_OPTIONS -UNDEBUG)
find_package(fcl CONFIG REQUIRED)
find_package(ccd CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(Threads REQUIRED)

# Simbody 3.7's headers have comparisons that are ambiguous under C++20's rewritten operators,
# so its one client file is compiled as C++17 (its header, robot_kinematics.hpp, is C++17-clean).
add_library(arplan_sim_simbody OBJECT robot_kinematics.cpp)
set_target_properties(arplan_sim_simbody PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_include_directories(arplan_sim_simbody PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(arplan_sim_simbody PRIVATE ${Simbody_LIBRARIES} Eigen3::Eigen)
# Simbody views a Rotation's storage as rows and vectors; once inlined (notably under the
# sanitizers) GCC 12 reports that as out of bounds inside Simbody's own headers.
target_compile_options(arplan_sim_simbody PRIVATE -Wno-array-bounds)

add_library(arplan_sim
  $<TARGET_OBJECTS:arplan_sim_simbody>
  arm_chain.cpp
  bitmap_font.cpp
  collision_scene.cpp
  datum_bridge_reader.cpp
  manipulation.cpp
  nav_grid.cpp
  map_render.cpp
  navigation.cpp
  perception.cpp
  raster_image.cpp
  scenario.cpp
  sim_command.cpp
  sim_world.cpp
  sweep.cpp
  world_file.cpp
  world_spec.cpp
)
target_include_directories(arplan_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(arplan_sim
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE ${Simbody_LIBRARIES} fcl ccd PNG::PNG nlohmann_json::nlohmann_json)

add_executable(arplan-sim arplan_sim_main.cpp)
target_link_libraries(arplan-sim PRIVATE arplan_sim)

# Under ARPLAN_SIM_ONLY the top level configures nothing but sim/ and tests/sim/, so the sim
# benchmark is added from here; a full build adds it through bench/.
if(ARPLAN_SIM_ONLY AND EXISTS ${PROJECT_SOURCE_DIR}/bench/sim/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/bench/sim ${CMAKE_BINARY_DIR}/bench/sim)
endif()
