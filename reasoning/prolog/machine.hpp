// The solver: one query's proof search. It runs compiled clauses on explicit stacks (frames
// for continuations, choicepoints for alternatives, the trail for bindings), so proof depth
// costs heap memory, never C stack, and backtracking gives back everything allocated since
// the choicepoint. A Machine stops at each solution and resumes on demand: that is what makes
// (prolog ...) lazy.
#pragma once

#include <cstdlib>
#include <memory>
#include <new>
#include <unordered_map>
#include <vector>

#include "reasoning/prolog/database.hpp"
#include "reasoning/prolog/terms.hpp"

namespace arplan::prolog {

// The solver's stacks: like a vector, but a push stays inline (one compare), because frames
// and choicepoints are pushed on almost every inference. Only for trivially copyable T.
template <class T>
class Stack {
 public:
  Stack() = default;
  ~Stack() { std::free(items_); }
  Stack(const Stack&) = delete;
  Stack& operator=(const Stack&) = delete;
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](size_t i) { return items_[i]; }
  const T& operator[](size_t i) const { return items_[i]; }
  T& back() { return items_[size_ - 1]; }
  const T& back() const { return items_[size_ - 1]; }
  T& push(const T& v) {
    if (size_ == cap_) grow();
    items_[size_] = v;
    return items_[size_++];
  }
  void pop_back() { --size_; }
  void shrink_to(size_t n) { size_ = n; }

 private:
  void grow() {
    size_t cap = cap_ ? cap_ * 2 : 64;
    auto* p = static_cast<T*>(std::realloc(static_cast<void*>(items_), cap * sizeof(T)));
    if (!p) throw std::bad_alloc();
    items_ = p;
    cap_ = cap;
  }
  T* items_ = nullptr;
  size_t size_ = 0, cap_ = 0;
};

struct QueryOptions {
  bool occurs_check = false;
  size_t depth_limit = 3'000'000;  // frames (unfinished rule bodies) before an error
};

class Machine {
 public:
  Machine(std::shared_ptr<Database> db, QueryOptions options);
  ~Machine();
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  // Compiles the query; `bindings` is an alist of initial variable values.
  void start(Ctx& cx, Value query, Value bindings);
  // Finds the next solution; returns its bindings alist in *answer, or false when exhausted.
  bool next(Ctx& cx, Value* answer);
  void trace(Marker& m) const;

  // --- for builtins and native predicates
  TermStore h;
  Database& db() { return *db_; }
  Ctx& cx() { return *cx_; }
  Value to_lisp(Cell c) { return h.to_lisp(*cx_, c); }
  Cell from_lisp(Value v) { return h.from_lisp(*cx_, v); }
  // The builtin being called, with its arguments, as a Lisp term for error messages.
  Value current_goal();
  // Unifies c's head with args (c->arity cells); on failure nothing stays bound. For retract.
  bool match_head(const Clause* c, const Cell* args);

  // Every predicate call on this thread, for the benchmarks' LIPS figure; one count per thread,
  // so that interpreters on several threads do not race on it.
  static thread_local uint64_t inferences;

 private:
  struct Frame {
    const Instr* ret;
    uint32_t fb;      // first cell of the clause's variables in the store
    uint32_t cut_b;   // choicepoint height when the clause was called: what cut returns to
    uint32_t parent;  // the caller's frame
    uint32_t depth;   // logical recursion depth, kept across last-call reuse
  };
  enum class ChoiceKind : uint8_t { Alternative, Clauses, Native };
  struct Choice {
    ChoiceKind kind;
    bool disabled = false;  // soft-cut: skip when backtracked into
    uint8_t nargs = 0;
    uint32_t heap, frames, cur, args, natives, collectors, transients;
    size_t trail;
    const Instr* pc;  // the alternative, or where the call returns to
    // Clause alternatives: the candidates still to try.
    const ClauseSet* set = nullptr;
    const Bucket* bucket = nullptr;
    uint32_t pos = 0, end = 0;
    uint32_t depth = 0;
    uint64_t gen = 0;
  };

  bool run();
  bool backtrack();
  void push_choice(ChoiceKind kind, const Instr* pc);
  void pop_choice();
  void cut_to(uint32_t height);
  void set_boundary() { h.boundary = choices_.empty() ? 0 : choices_.back().heap; }

  Cell put(const Cell* tp, uint32_t fb);
  Cell put_arg(const Cell* tp, uint32_t fb) {
    Cell t = *tp;
    if (is_atomic(t)) return t;
    if (is_ref(t)) return h.at(fb + template_var_number(t));
    return put(tp, fb);
  }
  bool poppable(uint32_t frame) const {
    return frame + 1 == frames_.size() && (choices_.empty() || frame >= choices_.back().frames);
  }
  bool unify_head(const Cell* tp, Cell x, uint32_t fb);
  bool unify_head_inline(const Cell* tp, Cell x, uint32_t fb);
  bool call(Predicate* p, int n);
  bool call_clauses(Predicate* p, int n);
  bool call_native(Predicate* p, int n);
  bool retry_native(Choice& c);
  bool meta_call(const Instr* i, uint32_t fb);
  bool enter(const Clause* c, uint32_t cut_b, const Instr* ret);
  void push_frame(const Instr* ret, uint32_t fb, uint32_t cut_b, const Predicate* p);
  uint32_t depth_ = 0;  // depth of the frame making the current call
  // A single-call body entered without a frame: its call, made by the loop that called the
  // clause (call_pending), so tail recursion never nests C calls.
  const Instr* pending_ = nullptr;
  bool call_pending();
  void findall_end(const Instr* i, uint32_t fb, bool* ok);
  [[noreturn]] void undefined(const Predicate* p);
  [[noreturn, gnu::noinline]] void depth_exceeded(const Predicate* p);
  void poll();

  std::shared_ptr<Database> db_;
  QueryOptions options_;
  Ctx* cx_ = nullptr;
  const Instr* pc_ = nullptr;
  uint32_t cur_ = 0;
  const Instr* goal_ = nullptr;  // the instruction being executed, for error messages
  uint32_t goal_fb_ = 0;
  Stack<Frame> frames_;
  Stack<Choice> choices_;
  std::vector<Cell> argstack_;  // saved arguments of clause choicepoints
  std::vector<Answers> natives_;
  std::vector<TermCopies> collectors_;
  std::vector<std::unique_ptr<Clause>> transients_;  // meta-called goals
  std::unique_ptr<Clause> query_;
  VarNames names_;
  uint32_t query_fb_ = 0;
  Cell args_[256];
  // Calls and retries between polls, which charge them to the step budget and notice Ctrl-C.
  static constexpr uint32_t kPollInterval = 1 << 16;
  uint32_t poll_countdown_ = kPollInterval;
  bool started_ = false, exhausted_ = false, running_ = false, broken_ = false;
  friend class PredicateCall;
};

}  // namespace arplan::prolog
