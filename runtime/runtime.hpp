// The interpreter's state (Runtime) and one thread of Lisp execution on it (Ctx). This is the
// native API that every layer's built-in functions are written against; hosts use the smaller
// embedding API in embedding/interpreter.hpp.
//
// Rooting rule: the collector runs only at safe points, which are function calls into Lisp.
// A native that keeps a freshly allocated Value in a C++ local across cx.call(...) must first
// put it on the value stack (cx.push, StackMark). Arguments are already on the value stack.
#pragma once

#include <atomic>
#include <csignal>
#include <cstdint>
#include <deque>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "runtime/heap.hpp"
#include "runtime/stack_regions.hpp"
#include "runtime/value.hpp"

namespace arplan {

std::string to_string(const SourcePos& p);  // "file:line:col", or "" when unknown

struct Frame {
  Value fn;                    // the function called
  const SourcePos* call_site;  // where it was called from, when known
};

struct DynamicBinding {
  Symbol* symbol;
  Value value;
};

class Runtime;
class LispLibraries;

// Keeps one Value alive for as long as any copy of the handle exists; the root a host or an
// in-flight C++ exception holds.
class Handle {
 public:
  Handle() = default;
  Handle(Runtime& rt, Value v);
  Handle(const Handle& o);
  Handle& operator=(const Handle& o);
  Handle(Handle&& o) noexcept : rt_(o.rt_), slot_(o.slot_) { o.rt_ = nullptr; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { release(); }
  Value get() const;
  void set(Value v);
  Runtime* runtime() const { return rt_; }

 private:
  void release();
  Runtime* rt_ = nullptr;
  uint32_t slot_ = 0;
};

constexpr int kMaxMultipleValues = 32;

// One execution context: the main program has one, and every task fiber gets its own, with
// its own value stack, dynamic bindings, backtrace frames and multiple-value register.
struct Ctx {
  Ctx(Runtime& rt, size_t stack_slots);
  ~Ctx();
  Ctx(const Ctx&) = delete;
  Ctx& operator=(const Ctx&) = delete;

  Runtime& rt;
  Value* stack_base;
  Value* stack_limit;
  Value* sp;  // next free slot
  std::vector<DynamicBinding> dynamic;
  std::vector<Frame> frames;
  // The condition types of the handler-case forms active on this context, innermost last,
  // so that signal and warn can tell whether anything would handle a condition.
  std::vector<const std::vector<Value>*> handlers;
  Value mv[kMaxMultipleValues];
  int mv_count = 1;
  const Native* calling = nullptr;  // the native being called, for std::function natives
  uintptr_t c_stack_low = 0;        // lowest usable C stack address (plus a safety margin)
  uintptr_t c_stack_top = 0;        // highest address of that stack, when known
  Ctx* prev_live = nullptr;         // the runtime's list of live contexts, for GC roots
  Ctx* next_live = nullptr;
  void* user = nullptr;   // owned by higher layers (the plan layer keeps its task here)
  void* fiber = nullptr;  // the Fiber running this context, if any (fiber.cpp)

  Value& push(Value v) {
    if (sp >= stack_limit) stack_overflow();
    *sp = v;
    return *sp++;
  }
  Value pop() { return *--sp; }

  // Call a Lisp or native function. Safe point: may collect garbage.
  Value call(Value fn, const Value* args, int nargs);
  Value call(Value fn, std::initializer_list<Value> args) {
    return call(fn, args.begin(), static_cast<int>(args.size()));
  }

  // Throws a Lisp error when the C stack is nearly exhausted. Recursive C++ code over user
  // data (reader, printer, equal, the analyser) calls this.
  void check_c_stack() {
    char probe;
    if (reinterpret_cast<uintptr_t>(&probe) < c_stack_low) c_stack_overflow();
  }

  // Dynamic (special) variable access.
  Value symbol_value(Symbol* s) const;
  void set_symbol_value(Symbol* s, Value v);

  [[noreturn]] void stack_overflow();
  [[noreturn]] void c_stack_overflow();
};

// Restores the value stack on scope exit: `StackMark m(cx); Value& acc = cx.push(nil);`.
class StackMark {
 public:
  explicit StackMark(Ctx& cx) : cx_(cx), saved_(cx.sp) {}
  ~StackMark() { cx_.sp = saved_; }
  StackMark(const StackMark&) = delete;
  StackMark& operator=(const StackMark&) = delete;

 private:
  Ctx& cx_;
  Value* saved_;
};

struct Arity {
  Arity(int exactly) : min(exactly), max(exactly) {}  // NOLINT: an int is an exact arity
  Arity(int lo, int hi) : min(lo), max(hi) {}
  static Arity at_least(int lo) { return {lo, -1}; }
  int min, max;
};

struct Limits {
  size_t max_depth = 250'000;  // Lisp call depth before a stack-exhaustion error
  uint64_t step_budget = 0;    // function calls and loop iterations; 0 is unlimited
  size_t heap_cap = 0;         // bytes of live heap; 0 is unlimited
};

// Well-known symbols, interned once.
struct Symbols {
  Symbol *t, *quote, *function, *lambda, *quasiquote, *unquote, *unquote_splicing;
  Symbol *and_optional, *and_rest, *and_key, *and_body, *and_aux, *and_allow_other_keys;
  Symbol *standard_output, *error_output, *print_escape, *declare;
  Symbol *error, *simple_error, *type_error, *program_error, *unbound_variable, *undefined_function,
      *arithmetic_error, *division_by_zero, *control_error, *stack_exhausted, *reader_error,
      *file_error, *step_budget_exhausted, *heap_exhausted, *interrupted, *condition,
      *simple_condition, *warning, *serious_condition, *cell_error, *end_of_file, *parse_error;
};

class Runtime {
 public:
  explicit Runtime(Limits limits = {});
  ~Runtime();
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  // --- symbols and globals
  Symbol* intern(std::string_view name);
  Value keyword(std::string_view name);      // :name
  Value make_symbol(std::string_view name);  // uninterned
  const std::unordered_map<std::string, Symbol*>& symbol_table() const { return symbols_; }
  void define_global(std::string_view name, Value v);
  void define_special(std::string_view name, Value v);  // like defparameter

  // --- natives: `define_native("car", fn, 1, "doc")`; one that touches the file system says
  // so, `define_native("load", fn, 1, "doc", NativeAccess::FileSystem)`, and the sandbox
  // refuses it before it runs.
  Value define_native(std::string_view name, NativeFn fn, Arity arity, const char* doc,
                      NativeAccess access = NativeAccess::HeapOnly);
  Value make_native(Value name, NativeFn fn, Arity arity, const char* doc,
                    NativeAccess access = NativeAccess::HeapOnly);

  // --- allocation (never collects)
  Value cons(Value car, Value cdr);
  Value make_string(std::string_view s);
  Value make_float(double d);
  Value make_vector(size_t n, Value fill = Value::nil());
  Value make_hash_table(HashTest test);
  Value make_box(Value v);
  Value make_foreign(const ForeignClass* cls, void* data);
  Value make_integer(Ctx& cx, int64_t n);  // errors when n does not fit a fixnum
  Value list(std::initializer_list<Value> items);
  // Natives that are about to allocate `bytes` at once (make-array, make-string, make-list)
  // call this first: it charges the work to the step budget, and with a heap cap it signals
  // heap-exhausted rather than trying.
  void reserve(Ctx& cx, size_t bytes);

  // --- Lisp compiled into the program (runtime/libraries.hpp)
  // A library loaded on first need: `load` runs the first time code needs a global the runtime
  // lacks (the analyser meets an unbound symbol, or a function is called through one), so
  // programs that never need the library never pay for loading it. `name` is how notes to the
  // user name it ("the plan layer"). A user's definition of a name it defines wins, whether it
  // comes before or after the library loads.
  void defer_library(std::string name, std::function<void(Ctx&)> load);
  // Loads what is deferred; false when nothing was.
  bool load_deferred(Ctx& cx) { return deferred_pending_ && load_deferred_now(cx); }
  LispLibraries& libraries() { return *libraries_; }

  // --- garbage collection
  Heap& heap() { return heap_; }
  void collect(Ctx& cx);
  // Extra root sets for C++ code holding Values outside the value stacks (analysis, hosts).
  void add_root_set(std::vector<Value>* roots) { root_sets_.push_back(roots); }
  void remove_root_set(std::vector<Value>* roots);

  // --- handles (see Handle)
  uint32_t handle_acquire(Value v);
  void handle_retain(uint32_t slot) { handle_refs_[slot]++; }
  void handle_release(uint32_t slot);
  Value& handle_value(uint32_t slot) { return handle_values_[slot]; }

  // --- source positions of read forms, kept weakly per cons
  void note_position(Value form, SourcePos pos) { positions_[form.bits()] = pos; }
  const SourcePos* position_of(Value form) const;
  const std::string* intern_file_name(std::string_view name);

  // --- limits and interruption
  Limits limits;
  std::atomic<bool> interrupt_requested{false};  // set from a signal handler (Ctrl-C)
  uint64_t steps_taken = 0;
  uint64_t next_poll = 1024;  // steps_taken at which the next slow safe-point check runs
  int64_t next_block_token = 0;
  bool sandboxed = false;  // no file system or process access (fuzzing, untrusted code)
  std::ostream* output;    // where the stdout stream object writes
  std::ostream* errors;    // where the stderr stream object writes

  // --- contexts
  Ctx& main() { return *main_; }
  void link(Ctx* cx);
  void unlink(Ctx* cx);

  // --- condition types: name -> list of direct parents
  void define_condition_type(Symbol* name, std::vector<Symbol*> parents);
  // The type and its ancestors, nearest first (each once).
  std::vector<Symbol*> condition_lineage(Symbol* type) const;
  bool condition_type_p(Value name) const;
  bool subtype_of(Value type, Value ancestor) const;

  Symbols sym{};
  uint64_t gensym_counter = 0;
  std::shared_ptr<void> main_stack_state;  // fiber.cpp: the large stack evaluation runs on
  void* host = nullptr;                    // the embedding Interpreter, if any
  StackRegions stack_regions;              // outlives the heap, whose finalizers end contexts

 private:
  void mark_roots(Marker& m);

  Heap heap_;
  std::unordered_map<std::string, Symbol*> symbols_;
  std::vector<std::vector<Value>*> root_sets_;
  std::vector<Value> handle_values_;
  std::vector<uint32_t> handle_refs_;
  std::vector<uint32_t> handle_free_;
  std::unordered_map<uint64_t, SourcePos> positions_;
  std::deque<std::string> file_names_;
  std::unordered_map<Symbol*, std::vector<Symbol*>> condition_parents_;
  Ctx* live_ = nullptr;
  std::unique_ptr<Ctx> main_;
  std::unique_ptr<LispLibraries> libraries_;
  bool deferred_pending_ = false;
  bool load_deferred_now(Ctx& cx);
};

// --- typed access for natives; each throws a Lisp type-error naming what was expected.
[[noreturn]] void type_error(Ctx& cx, Value datum, std::string_view expected);
void charge_step_slow(Ctx& cx);
[[noreturn]] void signal_error(Ctx& cx, Symbol* condition_type, std::string message);
[[noreturn]] void signal_error_at(Ctx& cx, const SourcePos& pos, Symbol* condition_type,
                                  std::string message);
[[noreturn]] void simple_error(Ctx& cx, std::string message);
// The sandbox's one refusal: a file-error "WHO: file access is disabled in the sandbox".
[[noreturn]] void refuse_file_access(Ctx& cx, std::string_view who,
                                     const SourcePos* site = nullptr);

inline Cons* as_cons(Ctx& cx, Value v) {
  if (!v.is_cons()) type_error(cx, v, "a cons");
  return v.as<Cons>();
}
inline int64_t as_fixnum(Ctx& cx, Value v) {
  if (!v.is_fixnum()) type_error(cx, v, "an integer");
  return v.as_fixnum();
}
inline double as_real(Ctx& cx, Value v) {
  if (v.is_fixnum()) return static_cast<double>(v.as_fixnum());
  if (!v.is(Type::Float)) type_error(cx, v, "a number");
  return v.as<Float>()->value;
}
inline Symbol* as_symbol(Ctx& cx, Value v);  // nil is not a Symbol object: see symbol_name()
inline String* as_string(Ctx& cx, Value v) {
  if (!v.is(Type::String)) type_error(cx, v, "a string");
  return v.as<String>();
}
double as_double(Ctx& cx, Value v);  // any real number
inline Value car(Value v) { return v.is_cons() ? v.as<Cons>()->car : Value::nil(); }
inline Value cdr(Value v) { return v.is_cons() ? v.as<Cons>()->cdr : Value::nil(); }
std::string_view symbol_name(Value v);  // works for nil too
inline Symbol* as_symbol(Ctx& cx, Value v) {
  if (!v.is(Type::Symbol)) type_error(cx, v, "a symbol");
  return v.as<Symbol>();
}
inline bool is_function(Value v) { return v.is(Type::Closure) || v.is(Type::Native); }

// Counts one step of native work (per element of a long list walk) against the step budget,
// and notices Ctrl-C; unlike a safe point it never collects garbage.
inline void charge_step(Ctx& cx, uint64_t steps = 1) {
  Runtime& rt = cx.rt;
  rt.steps_taken += steps;
  if (rt.steps_taken >= rt.next_poll) charge_step_slow(cx);
}

// Cheap structural helpers used all over the natives.
size_t list_length(Ctx& cx, Value list);  // errors on a dotted or circular list
std::vector<Value> list_to_vector(Ctx& cx, Value list);
Value vector_to_list(Runtime& rt, const Value* items, size_t n);

bool eql(Value a, Value b);
bool equal(Ctx& cx, Value a, Value b);
bool equalp(Ctx& cx, Value a, Value b);

}  // namespace arplan
