// libFuzzer harness for the evaluator: runs the input as Lisp source in a sandboxed
// interpreter (no load, no file access) with a step budget, a heap cap and a modest depth
// limit, so every input ends quickly. A Lisp error is an expected outcome; only a crash, a
// leak, undefined behaviour or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/reusable_interpreter.hpp"
#include "fuzz/sandboxed_interpreter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // One interpreter for the whole run, reset after each input to its state before the first
  // (reusable_interpreter.hpp), so an input runs as in a fresh one and a crash replays alone.
  static auto* shared =
      new arplan::fuzz::ReusableInterpreter(arplan::fuzz::sandboxed_options(), {});
  std::string_view code(reinterpret_cast<const char*>(data), size);
  arplan::Interpreter& lisp = shared->prepare(code);
  try {
    arplan::Handle result = lisp.eval(code, "<fuzz>");
    lisp.print(result);
    lisp.print(result, false);
  } catch (const arplan::Error&) {
  }
  shared->reset();
  return 0;
}
