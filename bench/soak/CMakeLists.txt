# The soak (issue 12): the measuring code and workloads are a library the test shares
# (tests/soak/); the benchmark adds the long lengths and the pictures.
add_library(arplan_soak STATIC process_probe.cpp soak_workloads.cpp)
target_include_directories(arplan_soak PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(arplan_soak PUBLIC arplan_sim arplan_plans arplan_arplace_lisp)

add_executable(soak_bench soak_bench.cpp soak_picture.cpp)
target_link_libraries(soak_bench PRIVATE arplan_soak arplan_draw)
target_compile_definitions(soak_bench PRIVATE ARPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
