// libFuzzer harness for the evaluator: runs the input as Lisp source in a sandboxed
// interpreter (no load, no file access) with a step budget, a heap cap and a modest depth
// limit, so every input ends quickly. A Lisp error is an expected outcome; only a crash, a
// leak, undefined behaviour or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/sandboxed_interpreter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view code(reinterpret_cast<const char*>(data), size);
  // A fresh interpreter per input: an input may redefine any function or macro, so a shared
  // one would let earlier inputs change what later ones mean and crashes would not replay.
  // (Measured: sharing one only halves the time per input, since evaluation dominates.)
  arplan::Interpreter lisp(arplan::fuzz::sandboxed_options());
  try {
    arplan::Handle result = lisp.eval(code, "<fuzz>");
    lisp.print(result);
    lisp.print(result, false);
  } catch (const arplan::Error&) {
  }
  return 0;
}
