# Layer 1, core: values, heap and GC, reader and printer, analyser and evaluator, fibers.
add_library(arplan_runtime STATIC
  analyzer.cpp
  analyzer_forms.cpp
  apply.cpp
  builtins_core.cpp
  equality.cpp
  errors.cpp
  eval.cpp
  fiber.cpp
  heap.cpp
  libraries.cpp
  printer.cpp
  reader.cpp
  runtime.cpp
  stack_regions.cpp
)
target_include_directories(arplan_runtime PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# Hosts compile the headers too, so they get C++20 with the target.
target_compile_features(arplan_runtime PUBLIC cxx_std_20)
target_link_libraries(arplan_runtime PUBLIC Boost::context)

