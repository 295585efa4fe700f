# libFuzzer harnesses for every input a user hands over (configure with -DARPLAN_FUZZ=ON and
# clang; the top level already adds ASan and UBSan). See fuzz/README.md for how to run them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARPLAN_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
endif()

# libFuzzer steers by the coverage of the code under test, so the libraries get the coverage
# instrumentation too (fuzzer-no-link: without libFuzzer's main).
set(fuzzed_libraries arplan_runtime arplan_stdlib arplan_interpreter arplan_prolog arplan_plans)
if(ARPLAN_BUILD_SIM)
  list(APPEND fuzzed_libraries arplan_sim_objects arplan_sim_simbody)
endif()
foreach(lib ${fuzzed_libraries})
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# The reset the interpreter harnesses share, without coverage instrumentation (see its .cpp).
add_library(arplan_fuzz_reuse STATIC reusable_interpreter.cpp)
target_link_libraries(arplan_fuzz_reuse PUBLIC arplan_interpreter)

set(harnesses reader_fuzzer eval_fuzzer prolog_fuzzer trace_fuzzer plan_fuzzer)
if(ARPLAN_BUILD_SIM)
  list(APPEND harnesses world_fuzzer)
endif()
foreach(harness ${harnesses})
  add_executable(${harness} ${harness}.cpp)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
# arplan_runtime calls eql, which stdlib/equality.cpp defines; link the runtime first so the
# static-library scan finds it.
target_link_libraries(reader_fuzzer PRIVATE arplan_runtime arplan_stdlib)
target_link_libraries(eval_fuzzer PRIVATE arplan_fuzz_reuse arplan_interpreter)
target_link_libraries(prolog_fuzzer PRIVATE arplan_prolog)
target_link_libraries(trace_fuzzer PRIVATE arplan_plans)
target_link_libraries(plan_fuzzer PRIVATE arplan_fuzz_reuse arplan_plans)
if(ARPLAN_BUILD_SIM)
  target_link_libraries(world_fuzzer PRIVATE arplan_sim)
endif()

# Every input that once failed replays in ctest, one test per input, through its harness
# (libFuzzer runs each file given as an argument once).
foreach(harness ${harnesses})
  string(REPLACE "_fuzzer" "" name ${harness})
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  foreach(input ${inputs})
    get_filename_component(input_name ${input} NAME)
    add_test(NAME fuzz.${name}.${input_name}
             COMMAND ${harness} -rss_limit_mb=2048 -timeout=10 ${input})
  endforeach()
endforeach()
