# Layer 1, top floor: the embedding API (embedding/interpreter.hpp), the runtime with the
# standard library installed. It sits above stdlib/ so that runtime/ never includes stdlib/.
add_library(arplan_interpreter STATIC interpreter.cpp)
target_link_libraries(arplan_interpreter PUBLIC arplan_stdlib arplan_runtime)
