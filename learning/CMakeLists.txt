# Layer 5: learning ARPLACEs. The offline half collects experience in the simulator and fits a
# GSM (SVMs through libsvm, the PDM through Eigen); it runs inside rpl's loadable learning module.
find_package(Eigen3 CONFIG REQUIRED)
find_path(LIBSVM_INCLUDE libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)

if(ARPLAN_BUILD_SIM)
  # The offline half without the simulator: from an experience set to a GSM.
  add_library(arplan_learning_fit OBJECT
    experience.cpp
    gsm_learning.cpp
    learning_report.cpp
    marching_squares.cpp
    point_distribution_model.cpp
    svm_classifier.cpp
  )
  set_target_properties(arplan_learning_fit PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(arplan_learning_fit PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${LIBSVM_INCLUDE})
  target_link_libraries(arplan_learning_fit PUBLIC Eigen3::Eigen)

  # Collecting episodes, which needs the simulator.
  add_library(arplan_learning_collect OBJECT episodes.cpp)
  set_target_properties(arplan_learning_collect PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(arplan_learning_collect PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(arplan_learning_collect PUBLIC Eigen3::Eigen)

  set(LEARNING_OFFLINE_OBJECTS $<TARGET_OBJECTS:arplan_learning_fit>
                               $<TARGET_OBJECTS:arplan_learning_collect>)
  add_library(arplan_learning_offline STATIC ${LEARNING_OFFLINE_OBJECTS})
  target_include_directories(arplan_learning_offline PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(arplan_learning_offline PUBLIC arplan_sim Eigen3::Eigen ${LIBSVM_LIBRARY})

  # Loaded by `rpl learn` with dlopen (learn_module.hpp): the simulator's objects, the offline
  # half's and the GSM file code in one module, so rpl's start-up loads none of them. As with the
  # simulator module, the runtime's symbols resolve against the rpl executable.
  find_package(Simbody CONFIG REQUIRED)
  find_package(fcl CONFIG REQUIRED)
  find_package(ccd CONFIG REQUIRED)
  find_package(PNG REQUIRED)
  find_package(Threads REQUIRED)
  add_library(arplan_learn_module MODULE learn_module.cpp learn_command.cpp ${LEARNING_OFFLINE_OBJECTS}
              $<TARGET_OBJECTS:arplan_sim_objects> $<TARGET_OBJECTS:arplan_sim_simbody>)
  target_include_directories(arplan_learn_module PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(arplan_learn_module PRIVATE arplan_arplace Eigen3::Eigen ${LIBSVM_LIBRARY}
                        ${Simbody_LIBRARIES} fcl ccd PNG::PNG Threads::Threads)
  set_target_properties(arplan_learn_module PROPERTIES
    PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/arplan)
endif()
