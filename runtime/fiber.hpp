// Cooperative fibers (Boost.Context) for RPL tasks. Each fiber runs Lisp on its own mmap'd C
// stack, reserved large and committed lazily with a guard page below it, and has its own Ctx:
// value stack, dynamic bindings, backtrace frames. The collector scans every live Ctx.
#pragma once

#include <cstddef>
#include <exception>
#include <functional>
#include <memory>

#include "runtime/runtime.hpp"

namespace arplan {

struct FiberStackSize {
  size_t c_stack_bytes = size_t{256} << 20;  // reserved, not committed
  size_t value_stack_slots = size_t{1} << 20;
};

class Fiber {
 public:
  // Thrown out of yield into a fiber that is being destroyed; it is not a Lisp condition, so
  // handler-case lets it pass, and unwind-protect runs its cleanups.
  struct Unwind {};

  using Body = std::function<void(Ctx&)>;
  Fiber(Runtime& rt, Body body, FiberStackSize size = {});
  ~Fiber();  // unwinds a suspended fiber's stack (running its unwind-protect cleanups)
  Fiber(const Fiber&) = delete;
  Fiber& operator=(const Fiber&) = delete;

  // Runs the fiber until it yields or its body returns. An exception that escapes the body
  // (a Lisp error) is rethrown here, in the resumer. Returns true if the fiber can resume again.
  bool resume();
  bool finished() const;
  Ctx& context();

  // Called on a fiber: suspends it and returns to whoever resumed it.
  static void yield(Ctx& cx);
  // The fiber currently running cx, or null when cx is not a fiber's (e.g. the main context).
  static Fiber* of(Ctx& cx);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Runs `fn` on the runtime's large main stack (reserved at 4 GiB), so that deep recursion in
// the main program is bounded by the depth limit, never by the host thread's stack.
void run_on_main_stack(Runtime& rt, const std::function<void()>& fn);

}  // namespace arplan
