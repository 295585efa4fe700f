# The bottom floor: pictures and plots over Cairo (see plot.hpp). It depends on Cairo alone, so
# the simulator and the learning layer draw with the same code and neither needs the other.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)

add_library(arplan_draw STATIC colour_scale.cpp page_layout.cpp plot.cpp)
# Linked into the simulator module `rpl` loads as well as into static hosts.
set_target_properties(arplan_draw PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(arplan_draw PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_draw PRIVATE PkgConfig::CAIRO)
