# Layer 4: the projection simulator (world model, robot kinematics, collisions, process modules).
# Simbody lives only in robot_kinematics.cpp and FCL only in collision_scene.cpp, so the rest of
# the layer compiles without their heavy headers.

find_package(Simbody CONFIG REQUIRED)
# Debian builds Simbody without NDEBUG; consumers must see the same class layout.
set_property(TARGET SimTKcommon APPEND PROPERTY INTERFACE_COMPILE_OPTIONS -UNDEBUG)
find_package(fcl CONFIG REQUIRED)
find_package(ccd CONFIG REQUIRED)
find_package(Eigen3 CONFIG REQUIRED)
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

# World files are plain parsing (the runtime's reader, no Simbody, no FCL): their objects are
# also linked into `rpl` itself, so that `rpl arplace --world` reads a world without loading
# the simulator module.
add_library(arplan_world OBJECT world_file.cpp world_reader.cpp world_spec.cpp)
set_target_properties(arplan_world PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(arplan_world PUBLIC ${PROJECT_SOURCE_DIR})

# The layer's objects, built once and linked two ways: into the static arplan_sim for tests,
# benchmarks and C++ hosts, and into the module `rpl` loads on demand (see sim_module.hpp).
add_library(arplan_sim_objects OBJECT
  arm_chain.cpp
  collision_scene.cpp
  interruption.cpp
  manipulation.cpp
  nav_grid.cpp
  map_render.cpp
  navigation.cpp
  parallel_episodes.cpp
  perception.cpp
  progress_bar.cpp
  projection.cpp
  scenario.cpp
  sim_command.cpp
  sim_world.cpp
  sweep.cpp
)
set_target_properties(arplan_sim_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(arplan_sim_objects PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(arplan_sim_objects
  PUBLIC Eigen3::Eigen
  PRIVATE fcl ccd nlohmann_json::nlohmann_json arplan_draw)
set(SIM_OBJECTS $<TARGET_OBJECTS:arplan_sim_objects> $<TARGET_OBJECTS:arplan_sim_simbody>
                $<TARGET_OBJECTS:arplan_world>)
set(SIM_SYSTEM_LIBRARIES ${Simbody_LIBRARIES} fcl ccd Threads::Threads)

add_library(arplan_sim STATIC ${SIM_OBJECTS})
target_include_directories(arplan_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_sim PUBLIC arplan_runtime arplan_plans arplan_draw Eigen3::Eigen Threads::Threads
                      PRIVATE ${SIM_SYSTEM_LIBRARIES})

# Loaded by `rpl` with dlopen the first time a command needs the simulator, so that Simbody's,
# FCL's and LAPACK's shared libraries cost nothing to the rest of rpl's start-up. The runtime
# is not linked in: its symbols resolve against the rpl executable, which exports them.
add_library(arplan_sim_module MODULE sim_module.cpp ${SIM_OBJECTS})
target_include_directories(arplan_sim_module PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(arplan_sim_module PRIVATE Eigen3::Eigen arplan_draw ${SIM_SYSTEM_LIBRARIES})
set_target_properties(arplan_sim_module PROPERTIES
  PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/arplan)
