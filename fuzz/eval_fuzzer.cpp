// libFuzzer harness for the evaluator: runs the input as Lisp source in a sandboxed
// interpreter (no load, no file access) with a step budget, a heap cap and a modest depth
// limit, so every input ends quickly. A Lisp error is an expected outcome; only a crash, a
// leak, undefined behaviour or a hang is a finding.
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <streambuf>
#include <string_view>

#include "embedding/interpreter.hpp"

namespace {

// Swallows output, so printing still runs but the fuzzer's log stays readable.
class DiscardBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type ch) override { return traits_type::not_eof(ch); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

DiscardBuffer discard_buffer;
std::ostream discard(&discard_buffer);

arplan::Interpreter::Options fuzz_options() {
  arplan::Interpreter::Options o;
  o.limits.step_budget = 200'000;
  o.limits.heap_cap = size_t{64} << 20;
  o.limits.max_depth = 10'000;
  o.sandboxed = true;
  o.output = &discard;
  o.errors = &discard;
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view code(reinterpret_cast<const char*>(data), size);
  // A fresh interpreter per input: an input may redefine any function or macro, so a shared
  // one would let earlier inputs change what later ones mean and crashes would not replay.
  // (Measured: sharing one only halves the time per input, since evaluation dominates.)
  arplan::Interpreter lisp(fuzz_options());
  try {
    arplan::Handle result = lisp.eval(code, "<fuzz>");
    lisp.print(result);
    lisp.print(result, false);
  } catch (const arplan::Error&) {
  }
  return 0;
}
