// The interpreter the Lisp-level harnesses run an input in: sandboxed (no load, no file
// access), with a step budget, a heap cap and a modest depth limit so that every input ends
// quickly, and with its output swallowed, so printing still runs but the fuzzer's log stays
// readable.
#pragma once

#include <cstddef>
#include <ostream>
#include <streambuf>

#include "embedding/interpreter.hpp"

namespace arplan::fuzz {

class DiscardBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type ch) override { return traits_type::not_eof(ch); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

inline DiscardBuffer discard_buffer;
inline std::ostream discard(&discard_buffer);

inline Interpreter::Options sandboxed_options() {
  Interpreter::Options o;
  o.limits.step_budget = 200'000;
  o.limits.heap_cap = size_t{64} << 20;
  o.limits.max_depth = 10'000;
  o.sandboxed = true;
  o.output = &discard;
  o.errors = &discard;
  return o;
}

}  // namespace arplan::fuzz
