# Layer 5: learning ARPLACEs. The online half (a GSM file in, an ARPLACE map out) needs only
# Eigen and nlohmann-json, so it builds without the simulator, as a real robot would use it.
find_package(Eigen3 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

# The shipped models (learning/models/, made by `rpl learn`) are compiled in as strings.
set(SHIPPED_MODELS_CPP ${CMAKE_CURRENT_BINARY_DIR}/shipped_models_text.cpp)
add_custom_command(
  OUTPUT ${SHIPPED_MODELS_CPP}
  COMMAND ${CMAKE_COMMAND} -DLEFT=${CMAKE_CURRENT_SOURCE_DIR}/models/left.gsm.json
          -DRIGHT=${CMAKE_CURRENT_SOURCE_DIR}/models/right.gsm.json -DOUTPUT=${SHIPPED_MODELS_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_models.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/left.gsm.json
          ${CMAKE_CURRENT_SOURCE_DIR}/models/right.gsm.json
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_models.cmake
  COMMENT "Embedding the shipped GSMs")

add_library(arplan_arplace STATIC
  arplace.cpp
  atomic_file.cpp
  coverage_grid.cpp
  geometry.cpp
  gsm.cpp
  gsm_file.cpp
  joint_distance.cpp
  map_merging.cpp
  pose_convolution.cpp
  probability_map.cpp
  shipped_models.cpp
  statistics.cpp
  ${SHIPPED_MODELS_CPP}
)
set_target_properties(arplan_arplace PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(arplan_arplace PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_arplace PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)

# The offline half collects experience in the simulator and fits a GSM (SVMs through libsvm, the
# PDM through Eigen); rpl runs it inside its loadable learning module.
if(ARPLAN_BUILD_SIM)
  find_path(LIBSVM_INCLUDE libsvm/svm.h REQUIRED)
  find_library(LIBSVM_LIBRARY svm REQUIRED)
  find_package(Simbody CONFIG REQUIRED)
  find_package(fcl CONFIG REQUIRED)
  find_package(ccd CONFIG REQUIRED)
  find_package(Threads REQUIRED)

  # The world the shipped models were learned in, compiled in: the experiments' default world.
  set(SHIPPED_WORLD_CPP ${CMAKE_CURRENT_BINARY_DIR}/shipped_world_text.cpp)
  add_custom_command(
    OUTPUT ${SHIPPED_WORLD_CPP}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl
            -DOUTPUT=${SHIPPED_WORLD_CPP} -DNAME=kShippedModelsWorld
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
    DEPENDS ${PROJECT_SOURCE_DIR}/examples/worlds/kitchen.rpl
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
    COMMENT "Embedding the shipped models' world")

  add_library(arplan_learning_offline_objects OBJECT
    episodes.cpp
    experience.cpp
    experiment_command.cpp
    experiment_plots.cpp
    fixed_offset.cpp
    gsm_learning.cpp
    learn_command.cpp
    learning_report.cpp
    marching_squares.cpp
    pla4man_experiment.cpp
    point_distribution_model.cpp
    sim_geometry.cpp
    ${SHIPPED_WORLD_CPP}
    svm_classifier.cpp
  )
  set_target_properties(arplan_learning_offline_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(arplan_learning_offline_objects PUBLIC ${PROJECT_SOURCE_DIR}
                             PRIVATE ${LIBSVM_INCLUDE})
  target_link_libraries(arplan_learning_offline_objects PUBLIC Eigen3::Eigen)

  # For the tests, benchmarks and C++ hosts.
  add_library(arplan_learning_offline STATIC $<TARGET_OBJECTS:arplan_learning_offline_objects>)
  target_include_directories(arplan_learning_offline PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(arplan_learning_offline PUBLIC arplan_arplace arplan_sim arplan_draw
                        arplan_learning_pictures Eigen3::Eigen ${LIBSVM_LIBRARY})

  # Loaded by `rpl learn` with dlopen (learn_module.hpp): the simulator's objects, the offline
  # half's and the GSM file code in one module, so rpl's start-up loads none of them. As with the
  # simulator module, the runtime's symbols resolve against the rpl executable.
  add_library(arplan_learn_module MODULE learn_module.cpp
              $<TARGET_OBJECTS:arplan_learning_offline_objects>
              $<TARGET_OBJECTS:arplan_sim_objects> $<TARGET_OBJECTS:arplan_sim_simbody>)
  target_include_directories(arplan_learn_module PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(arplan_learn_module PRIVATE arplan_arplace Eigen3::Eigen ${LIBSVM_LIBRARY}
                        arplan_learning_pictures arplan_draw ${Simbody_LIBRARIES} fcl ccd
                        Threads::Threads)
  set_target_properties(arplan_learn_module PROPERTIES
    PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/arplan)
endif()

# ARPLACE in the plan language: the Lisp functions, the location resolver and the Prolog
# predicate optimized-action-location, over the online half (arplan_arplace). Never the
# simulator: a robot's plans use it without one.
set(ARPLACE_LISP_CPP ${CMAKE_CURRENT_BINARY_DIR}/arplace_lisp_source.cpp)
add_custom_command(
  OUTPUT ${ARPLACE_LISP_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/arplace.lisp
          -DOUTPUT=${ARPLACE_LISP_CPP} -DNAME=kArplaceLispSource
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arplace.lisp ${CMAKE_CURRENT_SOURCE_DIR}/embed_lisp.cmake
  COMMENT "Embedding learning/arplace.lisp")
add_library(arplan_arplace_lisp STATIC
  arplace_lisp.cpp
  arplace_prolog.cpp
  place_query.cpp
  ${ARPLACE_LISP_CPP}
)
target_include_directories(arplan_arplace_lisp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(arplan_arplace_lisp PUBLIC arplan_arplace arplan_plans arplan_prolog
                      arplan_runtime)

# The learning layer's pictures (the paper's Fig. 2, 4, 5, 6 and 8), drawn with arplan_draw. It
# needs no simulator, so it builds with ARPLAN_BUILD_SIM=OFF.
add_library(arplan_learning_pictures STATIC
  arplace_picture.cpp
  boundary_picture.cpp
  mode_picture.cpp
  picture_marks.cpp
  two_cups_plot.cpp
)
set_target_properties(arplan_learning_pictures PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(arplan_learning_pictures PUBLIC arplan_arplace arplan_draw)

# Loaded by `rpl arplace --png` with dlopen (pictures_module.hpp): Cairo and the pictures without
# the simulator, so rpl links no Cairo and a picture loads no Simbody. The online half's symbols
# resolve against the rpl executable, as the other modules' do.
add_library(arplan_pictures_module MODULE pictures_module.cpp)
target_link_libraries(arplan_pictures_module PRIVATE arplan_learning_pictures)
set_target_properties(arplan_pictures_module PROPERTIES
  PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/arplan)
