// Boost.Context fibers on mmap'd stacks. A stack is reserved with MAP_NORESERVE and a
// PROT_NONE guard page under it, so 10,000 fibers cost address space, not memory, and the
// Ctx's C-stack bound (checked by address on every call) turns deep recursion into a Lisp error
// well before the guard page.
#include "runtime/fiber.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <boost/context/fiber.hpp>

#include "runtime/errors.hpp"

#if defined(ARPLAN_ASAN)
#include <sanitizer/common_interface_defs.h>
#elif defined(ARPLAN_TSAN)
#include <sanitizer/tsan_interface.h>
#endif

namespace arplan {

namespace ctx = boost::context;

namespace {

size_t page_size() {
  static const size_t size = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  return size;
}

#if defined(ARPLAN_ASAN) || defined(ARPLAN_TSAN)
constexpr size_t kStackMargin = size_t{4} << 20;  // sanitizer frames are much larger
#else
constexpr size_t kStackMargin = size_t{512} << 10;
#endif

// How far below the fiber's entry Lisp may recurse: the stack less a margin for building the
// stack-exhaustion error (a quarter of a small stack at most) and what lies above the entry.
size_t usable_depth(size_t stack_bytes) {
  size_t margin = std::min(kStackMargin, stack_bytes / 4);
  return stack_bytes - margin - std::min<size_t>(64 << 10, stack_bytes / 8);
}

// A Boost.Context stack allocator: a guarded region from the runtime's pool (reserved, and
// committed on touch), given back when the fiber ends.
struct ReservedStack {
  Runtime* rt;
  size_t bytes;
  mutable char* usable = nullptr;  // lowest usable address, above the guard page
  ctx::stack_context allocate() const {
    size_t guard = page_size();
    void* base = rt->stack_regions.take(bytes + guard, true);
    usable = static_cast<char*>(base) + guard;
    ctx::stack_context sc;
    sc.size = bytes + guard;
    sc.sp = static_cast<char*>(base) + bytes + guard;
    return sc;
  }
  void deallocate(ctx::stack_context& sc) const {
    rt->stack_regions.give(static_cast<char*>(sc.sp) - sc.size, sc.size, true);
  }
};

// The sanitizers must be told about every stack switch: ASan, or it reports the other stack's
// frames as overflows when exceptions unwind; TSan, whose shadow call stack and clocks assume
// one stack per thread. Each fiber gets a TSan context of its own, switched to just before the
// stack is, and switching synchronises the two sides, since they run one at a time.
struct SanitizerSwitch {
  SanitizerSwitch(const SanitizerSwitch&) = delete;
  SanitizerSwitch& operator=(const SanitizerSwitch&) = delete;
#if defined(ARPLAN_TSAN)
  void* own = __tsan_create_fiber(0);
  void* resumer = nullptr;
  SanitizerSwitch() = default;
  ~SanitizerSwitch() { __tsan_destroy_fiber(own); }
  // Into the fiber, from whoever resumes it; that one is remembered for the way back.
  void enter(const void*, size_t) {
    resumer = __tsan_get_current_fiber();
    __tsan_switch_to_fiber(own, 0);
  }
  // Back to whoever resumed the fiber.
  void leave(const void*, size_t) { __tsan_switch_to_fiber(resumer, 0); }
  void finish(const void**, size_t*) {}
#elif defined(ARPLAN_ASAN)
  void* fake_stack = nullptr;
  SanitizerSwitch() = default;
  void enter(const void* bottom, size_t size) {
    __sanitizer_start_switch_fiber(&fake_stack, bottom, size);
  }
  void leave(const void* bottom, size_t size) { enter(bottom, size); }
  void finish(const void** old_bottom, size_t* old_size) {
    __sanitizer_finish_switch_fiber(fake_stack, old_bottom, old_size);
  }
#else
  SanitizerSwitch() = default;
  void enter(const void*, size_t) {}
  void leave(const void*, size_t) {}
  void finish(const void**, size_t*) {}
#endif
};

}  // namespace

struct Fiber::State {
  State(Runtime& rt, Body b, FiberStackSize size)
      : cx(rt, size.value_stack_slots), body(std::move(b)), stack{&rt, size.c_stack_bytes} {}
  Ctx cx;
  Body body;
  ReservedStack stack;
  ctx::fiber self;    // the suspended fiber, while it is not running
  ctx::fiber caller;  // whoever resumed it, while it runs
  bool started = false;
  bool done = false;
  bool unwinding = false;
  std::exception_ptr error;
  const void* stack_bottom = nullptr;
  size_t stack_size = 0;
  const void* caller_bottom = nullptr;
  size_t caller_size = 0;
  SanitizerSwitch sanitizer;
};

Fiber::Fiber(Runtime& rt, Body body, FiberStackSize size)
    : state_(std::make_unique<State>(rt, std::move(body), size)) {
  State* st = state_.get();
  st->cx.fiber = this;
  st->self = ctx::fiber(std::allocator_arg, st->stack, [st](ctx::fiber&& caller) {
    st->sanitizer.finish(&st->caller_bottom, &st->caller_size);
    st->caller = std::move(caller);
    char probe;
    st->cx.c_stack_top = reinterpret_cast<uintptr_t>(st->stack.usable + st->stack.bytes);
    st->cx.c_stack_low = reinterpret_cast<uintptr_t>(&probe) - usable_depth(st->stack.bytes);
    try {
      st->body(st->cx);
    } catch (const ctx::detail::forced_unwind&) {
      throw;
    } catch (const Unwind&) {
      // Destroyed while suspended: its cleanups have run.
    } catch (...) {
      st->error = std::current_exception();
    }
    st->done = true;
    st->sanitizer.leave(st->caller_bottom, st->caller_size);
    return std::move(st->caller);
  });
}

// A suspended fiber is resumed once more with an Unwind thrown out of its yield, so its
// unwind-protect cleanups run on its own stack, with the stack switches annotated as usual.
Fiber::~Fiber() {
  State* st = state_.get();
  if (!st->started || st->done) return;
  st->unwinding = true;
  try {
    resume();
  } catch (...) {
    // A cleanup that fails while unwinding has nowhere to report to.
  }
}

bool Fiber::resume() {
  State* st = state_.get();
  if (st->done) return false;
  st->started = true;
  st->sanitizer.enter(st->stack.usable, st->stack.bytes);
  st->self = std::move(st->self).resume();
  st->sanitizer.finish(nullptr, nullptr);
  if (st->error) {
    auto e = st->error;
    st->error = nullptr;
    std::rethrow_exception(e);
  }
  return !st->done;
}

bool Fiber::finished() const { return state_->done; }
Ctx& Fiber::context() { return state_->cx; }

Fiber* Fiber::of(Ctx& cx) { return static_cast<Fiber*>(cx.fiber); }

void Fiber::yield(Ctx& cx) {
  Fiber* f = of(cx);
  if (!f) simple_error(cx, "yield: not running in a task fiber");
  State* st = f->state_.get();
  st->sanitizer.leave(st->caller_bottom, st->caller_size);
  st->caller = std::move(st->caller).resume();
  st->sanitizer.finish(&st->caller_bottom, &st->caller_size);
  if (st->unwinding) {
    prepare_deep_unwind(cx);
    throw Unwind{};
  }
}

// The main stack: one long-lived fiber per runtime that runs jobs handed to it.
namespace {
struct MainStack {
  static constexpr size_t kBytes = size_t{4} << 30;
  explicit MainStack(Runtime& rt) : stack{&rt, kBytes} {}
  // The fiber is let run off its end rather than destroyed suspended: a forced unwind would
  // switch stacks behind ASan's back.
  ~MainStack() {
    if (!self) return;
    stopping = true;
    sanitizer.enter(stack.usable, stack.bytes);
    self = std::move(self).resume();
    sanitizer.finish(nullptr, nullptr);
  }
  ReservedStack stack;
  bool stopping = false;
  ctx::fiber self;
  ctx::fiber caller;
  const std::function<void()>* job = nullptr;
  std::exception_ptr error;
  bool running = false;
  SanitizerSwitch sanitizer;
  const void* caller_bottom = nullptr;
  size_t caller_size = 0;
};

MainStack& main_stack_of(Runtime& rt);
}  // namespace

void run_on_main_stack(Runtime& rt, const std::function<void()>& fn) {
  MainStack& ms = main_stack_of(rt);
  if (ms.running) {  // already on it (a native calling back into the embedding API)
    fn();
    return;
  }
  ms.job = &fn;
  ms.running = true;
  ms.sanitizer.enter(ms.stack.usable, ms.stack.bytes);
  ms.self = std::move(ms.self).resume();
  ms.sanitizer.finish(nullptr, nullptr);
  ms.running = false;
  if (ms.error) {
    auto e = ms.error;
    ms.error = nullptr;
    std::rethrow_exception(e);
  }
}

namespace {
MainStack& main_stack_of(Runtime& rt) {
  if (rt.main_stack_state) return *static_cast<MainStack*>(rt.main_stack_state.get());
  auto owned = std::make_shared<MainStack>(rt);
  MainStack* ms = owned.get();
  rt.main_stack_state = owned;
  Ctx* main_cx = &rt.main();
  ms->self = ctx::fiber(std::allocator_arg, ms->stack, [ms, main_cx](ctx::fiber&& caller) {
    ms->sanitizer.finish(&ms->caller_bottom, &ms->caller_size);
    ms->caller = std::move(caller);
    char probe;
    main_cx->c_stack_top = reinterpret_cast<uintptr_t>(ms->stack.usable + MainStack::kBytes);
    main_cx->c_stack_low = reinterpret_cast<uintptr_t>(&probe) - usable_depth(MainStack::kBytes);
    while (!ms->stopping) {
      try {
        (*ms->job)();
      } catch (const ctx::detail::forced_unwind&) {
        throw;
      } catch (...) {
        ms->error = std::current_exception();
      }
      ms->sanitizer.leave(ms->caller_bottom, ms->caller_size);
      ms->caller = std::move(ms->caller).resume();
      ms->sanitizer.finish(&ms->caller_bottom, &ms->caller_size);
    }
    ms->sanitizer.leave(ms->caller_bottom, ms->caller_size);
    return std::move(ms->caller);
  });
  return *ms;
}
}  // namespace

}  // namespace arplan
