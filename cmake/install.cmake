# `cmake --install` and the CMake package a host finds with find_package(arplan CONFIG): the
# static libraries as arplan::draw, runtime, stdlib, interpreter, prolog, plans, arplace (the
# online ARPLACE, Eigen only) and sim when built,
# their headers under include/arplan/ in the source tree's folder layout, and rpl with the
# simulator module it loads (bin/ and lib/arplan/, the relative place rpl looks in). The Lisp
# halves of the libraries are compiled in, so no Lisp file is installed.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ARPLAN_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/arplan)
set(ARPLAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/arplan)

set(arplan_exported_libraries draw runtime stdlib interpreter prolog plans arplace)
set(arplan_header_folders draw runtime stdlib embedding reasoning/prolog plans learning)
if(ARPLAN_BUILD_SIM)
  list(APPEND arplan_exported_libraries sim)
  list(APPEND arplan_header_folders sim)
endif()

foreach(name ${arplan_exported_libraries})
  # In the tree too, so that examples/ link the same names whether built here or installed.
  add_library(arplan::${name} ALIAS arplan_${name})
  set_target_properties(arplan_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(arplan_${name} INTERFACE
                             $<INSTALL_INTERFACE:${ARPLAN_INSTALL_INCLUDEDIR}>)
  install(TARGETS arplan_${name} EXPORT arplanTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endforeach()

# A sanitized build's libraries call the sanitizers' runtimes, so its hosts must link them too.
if(ARPLAN_SANITIZE OR ARPLAN_FUZZ)
  foreach(name ${arplan_exported_libraries})
    target_link_options(arplan_${name} INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  endforeach()
endif()
if(ARPLAN_TSAN)
  foreach(name ${arplan_exported_libraries})
    target_link_options(arplan_${name} INTERFACE $<INSTALL_INTERFACE:-fsanitize=thread>)
  endforeach()
endif()

foreach(folder ${arplan_header_folders})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${ARPLAN_INSTALL_INCLUDEDIR}/${folder}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "lisp" EXCLUDE PATTERN "library" EXCLUDE)
endforeach()

install(TARGETS rpl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS arplan_pictures_module LIBRARY DESTINATION lib/arplan)
if(ARPLAN_BUILD_SIM)
  install(TARGETS arplan_sim_module arplan_learn_module LIBRARY DESTINATION lib/arplan)
endif()

install(EXPORT arplanTargets NAMESPACE arplan:: DESTINATION ${ARPLAN_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/arplanConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/arplanConfig.cmake
                              INSTALL_DESTINATION ${ARPLAN_INSTALL_CMAKEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/arplanConfig.cmake DESTINATION ${ARPLAN_INSTALL_CMAKEDIR})
