// How Lisp errors and non-local exits travel through C++: as exceptions. A signalled condition
// carries its condition object (rooted by a Handle) and the Lisp backtrace captured when it
// was signalled; catch sites restore the context's stacks (ContextState).
#pragma once

#include <string>

#include "runtime/runtime.hpp"

namespace arplan {

// A signalled Lisp condition in flight.
struct LispThrow {
  Handle condition;
};

// block/return-from and catch/throw. For a block, `tag` is the activation's token; for
// catch/throw, the thrown tag. Unwind-protect roots both while its cleanup runs.
struct NonLocalExit {
  bool is_block;
  Value tag;
  Value value;
};

// What a catch site must restore so the context is as it was when the protected form began.
struct ContextState {
  explicit ContextState(Ctx& cx)
      : sp(cx.sp),
        dynamic(cx.dynamic.size()),
        frames(cx.frames.size()),
        handlers(cx.handlers.size()) {}
  void restore(Ctx& cx) const {
    cx.sp = sp;
    cx.dynamic.resize(dynamic);
    cx.frames.resize(frames);
    cx.handlers.resize(handlers);
  }
  Value* sp;
  size_t dynamic;
  size_t frames;
  size_t handlers;
};

// Under ASan, call before throwing: the sanitizer will not clean the redzones of the frames an
// exception unwinds when more than 64 MiB of stack is in use (deep recursion on our large
// stacks), so this does it instead. Nothing in other builds.
void prepare_deep_unwind_slow(Ctx& cx);
inline void prepare_deep_unwind(Ctx& cx) {
#if defined(ARPLAN_ASAN)
  prepare_deep_unwind_slow(cx);
#else
  (void)cx;
#endif
}

// Makes a condition object of `type` with a message, capturing the current backtrace.
Value make_condition(Ctx& cx, Value type, std::string message, Value slots = Value::nil());
[[noreturn]] void throw_condition(Ctx& cx, Value condition);

// The message of a condition, as `(format nil "~a" c)` prints it.
std::string condition_message(Ctx& cx, Value condition);
// "file:line:col: message" when the innermost frame's position is known, then backtrace lines.
std::string format_error_report(Ctx& cx, Value condition);

// Whether an active handler-case on cx would handle the condition.
bool has_handler(Ctx& cx, Value condition);

// How a function is named in messages and backtraces: its name, or (lambda).
std::string function_name(Ctx& cx, Value fn);

// The backtrace of cx's current frames, innermost first, one line per frame.
Value capture_backtrace(Ctx& cx);

}  // namespace arplan
