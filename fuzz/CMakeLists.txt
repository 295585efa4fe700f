# libFuzzer harnesses for the reader and the evaluator (configure with -DARPLAN_FUZZ=ON and
# clang; the top level already adds ASan and UBSan). See fuzz/README.md for how to run them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARPLAN_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
endif()

# libFuzzer steers by the coverage of the code under test, so the libraries get the coverage
# instrumentation too (fuzzer-no-link: without libFuzzer's main).
foreach(lib arplan_runtime arplan_stdlib arplan_interpreter)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

foreach(harness reader_fuzzer eval_fuzzer)
  add_executable(${harness} ${harness}.cpp)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
# arplan_runtime calls eql, which stdlib/equality.cpp defines; link the runtime first so the
# static-library scan finds it.
target_link_libraries(reader_fuzzer PRIVATE arplan_runtime arplan_stdlib)
target_link_libraries(eval_fuzzer PRIVATE arplan_interpreter)
