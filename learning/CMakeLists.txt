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
    marching_squares.cpp
    point_distribution_model.cpp
    svm_classifier.cpp
  )
  set_target_properties(arplan_learning_fit PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(arplan_learning_fit PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${LIBSVM_INCLUDE})
  target_link_libraries(arplan_learning_fit PUBLIC Eigen3::Eigen)

  # Collecting episodes and the `rpl learn` front end, which need the simulator.
  add_library(arplan_learning_collect OBJECT episodes.cpp)
  set_target_properties(arplan_learning_collect PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(arplan_learning_collect PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(arplan_learning_collect PUBLIC Eigen3::Eigen)

  set(LEARNING_OFFLINE_OBJECTS $<TARGET_OBJECTS:arplan_learning_fit>
                               $<TARGET_OBJECTS:arplan_learning_collect>)
  add_library(arplan_learning_offline STATIC ${LEARNING_OFFLINE_OBJECTS})
  target_include_directories(arplan_learning_offline PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(arplan_learning_offline PUBLIC arplan_sim Eigen3::Eigen ${LIBSVM_LIBRARY})
endif()
