// The clause compiler: Lisp clause terms to templates and instruction lists (clause.hpp).
// Control constructs are expanded inline into Try/Jump/Mark/CutTo sequences, which is what
// makes cut inside and/or/-> act on the clause while cut inside thnot, once, call and findall
// stays local: the compiler hands each sub-goal the slot its cut should return to.
#include "reasoning/prolog/clause.hpp"

#include "reasoning/prolog/database.hpp"
#include "runtime/printer.hpp"

namespace arplan::prolog {

void Clause::trace(Marker& m) const {
  for (Cell c : cells)
    if (is_atomic(c)) m.mark(atom_value(c));
}

std::string goal_text(Ctx& cx, Value goal) { return print_to_string(cx, goal, true); }

namespace {

constexpr int kClauseCut = -1;

class Compiler {
 public:
  Compiler(Ctx& cx, Database& db, Clause* c) : cx_(cx), db_(db), c_(c) {}

  void preset(const VarNames& vars) {
    for (auto& entry : vars) var_number(entry.first, nullptr);
  }
  void head(Value head) {
    Value args = head.is_cons() ? head.as<Cons>()->cdr : Value::nil();
    c_->arity = static_cast<uint32_t>(proper_length(args, head, "clause head"));
    c_->cells.resize(c_->arity);
    uint32_t k = 0;
    for (Value a = args; a.is_cons(); a = a.as<Cons>()->cdr, ++k) term(a.as<Cons>()->car, true, k);
    for (int k = 0; k < kKeyArgs && k < static_cast<int>(c_->arity); ++k) {
      Cell t = c_->cells[k];
      c_->keys[k] = is_ref(t) ? kVarKey : is_cons(t) ? kConsKey : atom_key(t);
    }
  }
  void body(Value goals, Op end) {
    for (Value g = goals; g.is_cons(); g = g.as<Cons>()->cdr) goal(g.as<Cons>()->car, kClauseCut);
    if (!goals.is_list() || !proper(goals)) bad_goal(goals, "a proper list of goals");
    emit(end);
  }
  void single(Value g, Op end) {
    goal(g, kClauseCut);
    emit(end);
  }
  // Fixes argument pointers once cells stop growing.
  void finish(VarNames* names) {
    for (auto& [i, offset] : arg_offsets_) c_->code[i].args = c_->cells.data() + offset;
    c_->nvars = nvars_;
    c_->single_call =
        c_->code.size() == 2 && c_->code[0].op == Op::Call && c_->code[1].op == Op::Proceed;
    if (names) *names = names_;
  }

 private:
  bool proper(Value l) {
    while (l.is_cons()) l = l.as<Cons>()->cdr;
    return l.is_nil();
  }
  size_t proper_length(Value l, Value whole, const char* what) {
    size_t n = 0;
    for (; l.is_cons(); l = l.as<Cons>()->cdr) ++n;
    if (!l.is_nil()) bad_goal(whole, std::string("a proper list as ") + what);
    return n;
  }
  [[noreturn]] void bad_goal(Value g, const std::string& expected) {
    signal_error(cx_, cx_.rt.sym.type_error,
                 "Prolog: " + goal_text(cx_, g) + " is not " + expected);
  }

  uint32_t var_number(Value sym, bool* first) {
    for (auto& [s, n] : names_)
      if (s == sym) {
        if (first) *first = false;
        return n;
      }
    if (first) *first = true;
    names_.emplace_back(sym, nvars_);
    return nvars_++;
  }
  uint32_t slot() { return nvars_++; }

  // Writes the template of t into cells[slot]. A cons template holds the distance from its
  // own cell to its pair, so the solver needs no base pointer to follow it.
  void term(Value t, bool in_head, uint32_t slot) {
    if (is_variable_symbol(t)) {
      bool first = true;
      uint32_t n = is_anonymous_symbol(t) ? nvars_++ : var_number(t, &first);
      c_->cells[slot] = template_var(n, in_head && first);
      return;
    }
    if (!t.is_cons()) {
      c_->cells[slot] = atom_cell(t);
      return;
    }
    cx_.check_c_stack();
    for (;;) {
      auto pair = static_cast<uint32_t>(c_->cells.size());
      c_->cells.resize(pair + 2);
      c_->cells[slot] = make_cons(pair - slot);
      term(t.as<Cons>()->car, in_head, pair);
      t = t.as<Cons>()->cdr;
      slot = pair + 1;
      if (!t.is_cons()) {
        term(t, in_head, slot);
        return;
      }
    }
  }

  size_t emit(Op op, int32_t a = 0) {
    c_->code.push_back(Instr{op, 0, a, nullptr, nullptr});
    return c_->code.size() - 1;
  }
  size_t emit_args(Op op, int32_t a, Value args, Predicate* pred) {
    size_t i = emit(op, a);
    auto offset = static_cast<uint32_t>(c_->cells.size());
    size_t n = 0;
    for (Value l = args; l.is_cons(); l = l.as<Cons>()->cdr) ++n;
    if (n > 255) bad_goal(args, "a goal of at most 255 arguments");
    c_->cells.resize(offset + n);
    size_t k = 0;
    for (Value l = args; l.is_cons(); l = l.as<Cons>()->cdr, ++k)
      term(l.as<Cons>()->car, false, static_cast<uint32_t>(offset + k));
    c_->code[i].nargs = static_cast<uint8_t>(n);
    c_->code[i].pred = pred;
    arg_offsets_.emplace_back(i, offset);
    return i;
  }
  void patch(size_t at) { c_->code[at].a = static_cast<int32_t>(c_->code.size() - at); }
  void cut(int cut_slot) {
    if (cut_slot == kClauseCut)
      emit(Op::Cut);
    else
      emit(Op::CutTo, cut_slot);
  }
  // A goal whose cuts are local: they cut back to the height at its start.
  void opaque(Value g) {
    int s = static_cast<int>(slot());
    emit(Op::Mark, s);
    goal(g, s);
  }
  // The common shape of thnot, ->, *-> and ignore: try `cond` under a choicepoint.
  void negation(Value g) {
    int s0 = static_cast<int>(slot());
    emit(Op::Mark, s0);
    size_t t = emit(Op::Try);
    opaque(g);
    emit(Op::CutTo, s0);
    emit(Op::Fail);
    patch(t);
  }
  void conditional(Value cond, Value then, Value otherwise, bool has_else, bool soft,
                   int cut_slot) {
    int s0 = static_cast<int>(slot());
    emit(Op::Mark, s0);
    size_t t = emit(Op::Try);
    opaque(cond);
    emit(soft ? Op::SoftCut : Op::CutTo, s0);
    goal(then, cut_slot);
    size_t j = emit(Op::Jump);
    patch(t);
    if (has_else)
      goal(otherwise, cut_slot);
    else
      emit(Op::Fail);
    patch(j);
  }

  void goal(Value g, int cut_slot) {
    cx_.check_c_stack();
    if (is_variable_symbol(g)) {
      emit_args(Op::Meta, 0, cx_.rt.cons(g, Value::nil()), nullptr);
      return;
    }
    if (g.is(Type::Symbol) && !g.is_nil()) g = cx_.rt.cons(g, Value::nil());
    if (!g.is_cons() || !g.as<Cons>()->car.is(Type::Symbol) || g.as<Cons>()->car.is_nil() ||
        is_variable_symbol(g.as<Cons>()->car))
      bad_goal(g, "a callable goal (a list starting with a predicate name)");
    Value name = g.as<Cons>()->car, args = g.as<Cons>()->cdr;
    size_t n = proper_length(args, g, "goal arguments");
    auto arg = [&](size_t k) {
      Value l = args;
      while (k--) l = l.as<Cons>()->cdr;
      return l.as<Cons>()->car;
    };
    auto& s = db_.sym;
    if (name == s.and_) {
      for (Value l = args; l.is_cons(); l = l.as<Cons>()->cdr) goal(l.as<Cons>()->car, cut_slot);
    } else if (name == s.or_) {
      if (n == 0) emit(Op::Fail);
      std::vector<size_t> jumps;
      for (size_t k = 0; k < n; ++k) {
        if (k + 1 == n) {
          goal(arg(k), cut_slot);
          break;
        }
        size_t t = emit(Op::Try);
        goal(arg(k), cut_slot);
        jumps.push_back(emit(Op::Jump));
        patch(t);
      }
      for (size_t j : jumps) patch(j);
    } else if ((name == s.not_ || name == s.thnot) && n == 1) {
      negation(arg(0));
    } else if ((name == s.if_then || name == s.soft_if) && (n == 2 || n == 3)) {
      conditional(arg(0), arg(1), n == 3 ? arg(2) : Value::nil(), n == 3, name == s.soft_if,
                  cut_slot);
    } else if (name == s.once && n == 1) {
      int s0 = static_cast<int>(slot());
      emit(Op::Mark, s0);
      goal(arg(0), s0);
      emit(Op::CutTo, s0);
    } else if (name == s.ignore && n == 1) {
      int s0 = static_cast<int>(slot());
      emit(Op::Mark, s0);
      size_t t = emit(Op::Try);
      opaque(arg(0));
      emit(Op::CutTo, s0);
      patch(t);
    } else if (name == s.call && n >= 1) {
      Value target = arg(0);
      if (!target.is_cons()) {
        emit_args(Op::Meta, 0, args, nullptr);
      } else {
        std::vector<Value> parts = list_to_vector(cx_, target);
        for (size_t k = 1; k < n; ++k) parts.push_back(arg(k));
        opaque(vector_to_list(cx_.rt, parts.data(), parts.size()));
      }
    } else if (name == s.cut && n == 0) {
      cut(cut_slot);
    } else if (name == s.true_ && n == 0) {
    } else if ((name == s.fail || name == s.false_) && n == 0) {
      emit(Op::Fail);
    } else if (name == s.findall && n == 3) {
      int col = static_cast<int>(slot());
      emit(Op::FindallBegin, col);
      size_t t = emit(Op::Try);
      opaque(arg(1));
      emit_args(Op::FindallAdd, col, cx_.rt.cons(arg(0), Value::nil()), nullptr);
      emit(Op::Fail);
      patch(t);
      emit_args(Op::FindallEnd, col, cx_.rt.cons(arg(2), Value::nil()), nullptr);
    } else if (name == s.forall && n == 2) {
      // forall(C, A) is thnot(C and thnot(A)).
      Value inner = cx_.rt.list({s.thnot, arg(1)});
      negation(cx_.rt.list({s.and_, arg(0), inner}));
    } else {
      emit_args(Op::Call, 0, args, db_.predicate(name, static_cast<int>(n)));
    }
  }

  Ctx& cx_;
  Database& db_;
  Clause* c_;
  uint32_t nvars_ = 0;
  VarNames names_;
  std::vector<std::pair<size_t, uint32_t>> arg_offsets_;
};

}  // namespace

Clause* compile_clause(Ctx& cx, Database& db, Value head, Value body) {
  if (head.is(Type::Symbol) && !head.is_nil()) head = cx.rt.cons(head, Value::nil());
  if (!head.is_cons() || !head.as<Cons>()->car.is(Type::Symbol) || head.as<Cons>()->car.is_nil() ||
      is_variable_symbol(head.as<Cons>()->car))
    signal_error(cx, cx.rt.sym.type_error,
                 "Prolog: the clause head " + goal_text(cx, head) +
                     " is not a list starting with a predicate name");
  auto c = std::make_unique<Clause>();
  Compiler comp(cx, db, c.get());
  comp.head(head);
  if (!body.is_nil()) comp.body(body, Op::Proceed);
  comp.finish(nullptr);
  c->pred = db.predicate(head.as<Cons>()->car, static_cast<int>(c->arity));
  return c.release();
}

Clause* compile_goal(Ctx& cx, Database& db, Value goal, bool is_query, const VarNames& preset,
                     VarNames* names) {
  auto c = std::make_unique<Clause>();
  Compiler comp(cx, db, c.get());
  comp.preset(preset);
  comp.single(goal, is_query ? Op::Halt : Op::Proceed);
  comp.finish(names);
  return c.release();
}

}  // namespace arplan::prolog
