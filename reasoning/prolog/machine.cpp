// The solver loop (machine.hpp). Instructions run in a flat loop; a call to a clause pushes a
// frame only when the clause has a body, and a choicepoint only when a second candidate
// survives the index and key checks, so deterministic code leaves nothing to backtrack into.
#include "reasoning/prolog/machine.hpp"

#include <algorithm>
#include <string>

namespace arplan::prolog {

thread_local uint64_t Machine::inferences = 0;

namespace {
constexpr uint32_t kNoFrame = UINT32_MAX;
constexpr size_t kIndexFrom = 8;  // smaller predicates are scanned with key checks only

Cell call_key(Cell a) { return is_ref(a) ? kVarKey : is_cons(a) ? kConsKey : atom_key(a); }

// Keys of the call's first arguments, computed only where some clause could disagree. Returns
// the mask of the arguments whose key can reject a clause (bound here, keyed by some clause).
// Those arguments are left dereferenced, so head unification starts at the value; that is
// safe because the bindings followed are older than the call.
[[gnu::always_inline]] inline unsigned call_keys(const TermStore& h, const ClauseSet* set,
                                                 Cell* args, Cell* keys) {
  unsigned live = 0;
  for (unsigned mask = set->key_mask; mask; mask &= mask - 1) {  // bits only below the arity
    int k = __builtin_ctz(mask);
    args[k] = h.deref(args[k]);
    keys[k] = call_key(args[k]);
    if (keys[k] != kVarKey) live |= 1u << k;
  }
  return live;
}

[[gnu::always_inline]] inline bool keys_match(const Clause* c, const Cell* keys, unsigned live) {
  for (; live; live &= live - 1) {
    int k = __builtin_ctz(live);
    if (c->keys[k] != kVarKey && c->keys[k] != keys[k]) return false;
  }
  return true;
}

}  // namespace

Machine::Machine(std::shared_ptr<Database> db, QueryOptions options)
    : db_(std::move(db)), options_(options) {
  h.occurs_check = options.occurs_check;
  db_->attach(this);
}

Machine::~Machine() { db_->detach(this); }

void Machine::trace(Marker& m) const {
  h.trace(m);
  for (const TermCopies& c : collectors_) c.trace(m);
  for (const auto& c : transients_) c->trace(m);
  if (query_) query_->trace(m);
  for (auto& [sym, _] : names_) m.mark(sym);
  for (Cell c : argstack_)
    if (is_atomic(c)) m.mark(atom_value(c));
}

void Machine::start(Ctx& cx, Value query, Value bindings) {
  cx_ = &cx;
  h.cx = &cx;
  // The store lives outside the Lisp heap; under a heap cap it is held to the cap itself.
  if (size_t cap = cx.rt.limits.heap_cap)
    h.cell_limit = static_cast<uint32_t>(std::min<size_t>(h.cell_limit, cap / sizeof(Cell)));
  VarNames preset;
  for (Value l = bindings; l.is_cons(); l = l.as<Cons>()->cdr) {
    Value b = l.as<Cons>()->car;
    if (!b.is_cons() || !is_variable_symbol(b.as<Cons>()->car))
      type_error(cx, b, "a binding (?variable . value)");
    preset.emplace_back(b.as<Cons>()->car, 0);
  }
  query_.reset(compile_goal(cx, *db_, query, true, preset, &names_));
  query_fb_ = h.alloc(query_->nvars);
  for (uint32_t i = 0; i < query_->nvars; ++i) h.at(query_fb_ + i) = make_ref(query_fb_ + i);
  for (Value l = bindings; l.is_cons(); l = l.as<Cons>()->cdr) {
    Value b = l.as<Cons>()->car;
    for (auto& [sym, n] : names_)
      if (sym == b.as<Cons>()->car) {
        Cell v = h.from_lisp(cx, b.as<Cons>()->cdr);
        if (!h.unify(make_ref(query_fb_ + n), v)) exhausted_ = true;  // contradictory bindings
      }
  }
  frames_.push({nullptr, query_fb_, 0, kNoFrame, 0});
  cur_ = 0;
  pc_ = query_->code.data();
}

bool Machine::next(Ctx& cx, Value* answer) {
  if (broken_)
    simple_error(cx, "Prolog: this query was abandoned by an error and cannot be resumed");
  if (running_)
    simple_error(cx, "Prolog: a query's lazy list was forced from inside the same query");
  if (exhausted_) return false;
  struct Running {
    Machine& m;
    ~Running() {
      if (m.running_) m.broken_ = true;  // left by an exception
      m.running_ = false;
    }
  } guard{*this};
  running_ = true;
  cx_ = &cx;
  h.cx = &cx;
  bool found = started_ ? backtrack() && run() : run();
  started_ = true;
  running_ = false;
  if (!found) {
    exhausted_ = true;
    return false;
  }
  // Each unbound variable is named after the first query variable that reaches it.
  std::unordered_map<uint32_t, Value> vnames;
  for (auto& [sym, n] : names_) {
    Cell d = h.deref(make_ref(query_fb_ + n));
    if (is_ref(d)) vnames.try_emplace(cell_index(d), sym);
  }
  Value head = Value::nil(), tail = Value::nil();
  for (auto& [sym, n] : names_) {
    if (is_anonymous_symbol(sym)) continue;
    Cell d = h.deref(make_ref(query_fb_ + n));
    if (is_ref(d) && vnames[cell_index(d)] == sym) continue;  // unbound
    Value pair = cx.rt.cons(sym, h.to_lisp(cx, d, vnames));
    Value cell = cx.rt.cons(pair, Value::nil());
    if (tail.is_nil())
      head = cell;
    else
      tail.as<Cons>()->cdr = cell;
    tail = cell;
  }
  *answer = head;
  return true;
}

// --- building and matching templates

Cell Machine::put(const Cell* tp, uint32_t fb) {
  Cell t = *tp;
  if (is_atomic(t)) return t;
  if (is_ref(t)) return h.at(fb + template_var_number(t));
  uint32_t first = h.alloc(2);
  uint32_t at = first;
  for (;;) {
    const Cell* pair = tp + cell_index(t);
    Cell car = put_arg(pair, fb);  // inline for an atom or variable, a call for a cons
    h.at(at) = car;
    tp = pair + 1;
    t = *tp;
    if (!is_cons(t)) {
      h.at(at + 1) = is_atomic(t) ? t : h.at(fb + template_var_number(t));
      return make_cons(first);
    }
    uint32_t next = h.alloc(2);
    h.at(at + 1) = make_cons(next);
    at = next;
  }
}

// The head unifier, inlined where clauses are entered; nested cars go through unify_head.
[[gnu::always_inline]] inline bool Machine::unify_head_inline(const Cell* tp, Cell x, uint32_t fb) {
  for (;;) {
    Cell t = *tp;
    if (is_ref(t)) {
      uint32_t v = fb + template_var_number(t);
      if (template_var_first(t)) {
        h.at(v) = x;
        return true;
      }
      return h.unify(h.at(v), x);
    }
    x = h.deref(x);
    if (is_atomic(t)) {
      if (is_ref(x)) return h.bind(cell_index(x), t);
      return is_atomic(x) && atoms_equal(t, x);
    }
    if (is_ref(x)) return h.bind(cell_index(x), put(tp, fb));
    if (!is_cons(x)) return false;
    const Cell* pair = tp + cell_index(t);
    uint32_t j = cell_index(x);
    Cell car = *pair;
    if (is_ref(car) && template_var_first(car))
      h.at(fb + template_var_number(car)) = h.at(j);  // the common car, without a call
    else if (!unify_head(pair, h.at(j), fb))
      return false;
    tp = pair + 1;
    x = h.at(j + 1);
  }
}

bool Machine::unify_head(const Cell* tp, Cell x, uint32_t fb) {
  return unify_head_inline(tp, x, fb);
}

bool Machine::match_head(const Clause* c, const Cell* args) {
  size_t mark = h.trail_size();
  uint32_t top = h.top(), boundary = h.boundary;
  h.boundary = top;  // trail every binding, so a failed match can be undone here
  uint32_t fb = h.alloc(c->nvars);
  for (uint32_t i = 0; i < c->nvars; ++i) h.at(fb + i) = make_ref(fb + i);
  bool ok = true;
  for (uint32_t k = 0; k < c->arity && ok; ++k) ok = unify_head(&c->cells[k], args[k], fb);
  h.boundary = boundary;
  if (!ok) {
    h.undo_to(mark);
    h.reset_top(top);
  }
  return ok;
}

// --- choicepoints

void Machine::push_choice(ChoiceKind kind, const Instr* pc) {
  Choice& c = choices_.push(Choice{});
  c.kind = kind;
  c.heap = h.top();
  c.trail = h.trail_size();
  c.frames = static_cast<uint32_t>(frames_.size());
  c.cur = cur_;
  c.args = static_cast<uint32_t>(argstack_.size());
  c.natives = static_cast<uint32_t>(natives_.size());
  c.collectors = static_cast<uint32_t>(collectors_.size());
  c.transients = static_cast<uint32_t>(transients_.size());
  c.pc = pc;
  h.boundary = c.heap;
}

void Machine::pop_choice() {
  Choice& c = choices_.back();
  argstack_.resize(c.args);
  natives_.resize(c.natives);
  choices_.pop_back();
  set_boundary();
}

void Machine::cut_to(uint32_t height) {
  if (height >= choices_.size()) return;
  argstack_.resize(choices_[height].args);
  natives_.resize(choices_[height].natives);
  choices_.shrink_to(height);
  set_boundary();
}

bool Machine::backtrack() {
  for (;;) {
    if (choices_.empty()) return false;
    // A retry loop may never make a call ((between 1 inf ?x) then an inline (fail)).
    if (--poll_countdown_ == 0) poll();
    Choice& c = choices_.back();
    h.undo_to(c.trail);
    h.reset_top(c.heap);
    frames_.shrink_to(c.frames);
    collectors_.resize(c.collectors);
    transients_.resize(c.transients);
    cur_ = c.cur;
    pc_ = c.pc;
    switch (c.kind) {
      case ChoiceKind::Alternative: {
        bool disabled = c.disabled;
        pop_choice();
        if (disabled) continue;
        return true;
      }
      case ChoiceKind::Clauses: {
        int n = c.nargs;
        std::copy(argstack_.begin() + c.args, argstack_.begin() + c.args + n, args_);
        const ClauseSet* set = c.set;
        Cell keys[kKeyArgs];
        unsigned live = call_keys(h, set, args_, keys);
        auto clause_at = [&](uint32_t pos) {
          return set->clauses[c.bucket ? (*c.bucket)[pos] : pos];
        };
        const Clause* now = clause_at(c.pos);
        uint32_t pos = c.pos + 1;
        while (pos < c.end &&
               (!clause_at(pos)->alive_at(c.gen) || !keys_match(clause_at(pos), keys, live)))
          ++pos;
        auto height = static_cast<uint32_t>(choices_.size() - 1);
        depth_ = c.depth;
        if (pos < c.end)
          c.pos = pos;
        else
          pop_choice();
        ++inferences;
        if (enter(now, height, pc_)) return true;
        continue;
      }
      case ChoiceKind::Native:
        if (retry_native(c)) return true;
        pop_choice();
        continue;
    }
  }
}

// --- calls

void Machine::depth_exceeded(const Predicate* p) {
  signal_error(*cx_, cx_->rt.sym.stack_exhausted,
               "Prolog: proof depth limit of " + std::to_string(options_.depth_limit) +
                   " exceeded in " + (p ? p->label() : std::string("call")) +
                   " (infinite recursion?); *prolog-depth-limit* sets the limit");
}

[[gnu::always_inline]] inline void Machine::push_frame(const Instr* ret, uint32_t fb,
                                                       uint32_t cut_b, const Predicate* p) {
  if (depth_ >= options_.depth_limit) [[unlikely]]
    depth_exceeded(p);
  frames_.push({ret, fb, cut_b, cur_, depth_ + 1});
  cur_ = static_cast<uint32_t>(frames_.size() - 1);
}

bool Machine::enter(const Clause* c, uint32_t cut_b, const Instr* ret) {
  uint32_t fb = h.alloc(c->nvars);
  for (uint32_t i = 0; i < c->nvars; ++i) h.at(fb + i) = make_ref(fb + i);
  for (uint32_t k = 0; k < c->arity; ++k) {
    Cell t = c->cells[k];
    if (is_ref(t) && template_var_first(t))
      h.at(fb + template_var_number(t)) = args_[k];  // the common case, without a call
    else if (!unify_head_inline(&c->cells[k], args_[k], fb))
      return false;
  }
  if (c->code.empty()) {
    pc_ = ret;
    return true;
  }
  if (c->single_call) {
    // The frame would be popped by its own last call at once: build the call's arguments
    // here and leave the call to call_pending. Depth counts it as if the frame were made.
    if (depth_ >= options_.depth_limit) [[unlikely]]
      depth_exceeded(c->pred);
    const Instr* i = c->code.data();
    for (int k = 0; k < i->nargs; ++k) args_[k] = put_arg(&i->args[k], fb);
    goal_ = i;
    ++depth_;
    pc_ = ret;
    pending_ = i;
    return true;
  }
  push_frame(ret, fb, cut_b, c->pred);
  pc_ = c->code.data();
  return true;
}

void Machine::undefined(const Predicate* p) {
  signal_error(*cx_, cx_->rt.sym.undefined_function, "Prolog: undefined predicate " + p->label());
}

void Machine::poll() {
  poll_countdown_ = kPollInterval;
  charge_step(*cx_, kPollInterval);  // signals step-budget-exhausted or interrupted
}

[[gnu::always_inline]] inline bool Machine::call(Predicate* p, int n) {
  ++inferences;
  if (--poll_countdown_ == 0) poll();
  switch (p->kind) {
    case Predicate::Kind::Builtin:
      return p->builtin(*this, args_, n);
    case Predicate::Kind::Native:
      return call_native(p, n);
    case Predicate::Kind::Clauses:
      return call_clauses(p, n);
  }
  return false;
}

bool Machine::call_clauses(Predicate* p, int n) {
  const ClauseSet* set = p->set;
  if (!set || set->clauses.empty()) {
    if (!p->defined()) undefined(p);
    return false;
  }
  uint64_t gen = db_->generation;
  Cell keys[kKeyArgs];
  unsigned live = call_keys(h, set, args_, keys);
  const Bucket* bucket = nullptr;
  auto end = static_cast<uint32_t>(set->clauses.size());
  if (end >= kIndexFrom) {
    // Pick the bound argument with the fewest candidates.
    for (unsigned rest = live; rest; rest &= rest - 1) {
      int k = __builtin_ctz(rest);
      ArgIndex* ix = const_cast<ClauseSet*>(set)->index_for(k);
      if (!ix) continue;
      auto it = ix->buckets.find(keys[k]);
      const Bucket* b = it == ix->buckets.end() ? &ix->var_clauses : &it->second;
      if (b->size() < end) {
        bucket = b;
        end = static_cast<uint32_t>(b->size());
      }
    }
  }
  // Clauses of a predicate no one asserts into are all alive: a fact group's redefinition
  // makes a new set, so only dynamic predicates need the generation test.
  bool dynamic = p->dynamic;
  auto usable = [&](const Clause* c) {
    return (!dynamic || c->alive_at(gen)) && keys_match(c, keys, live);
  };
  uint32_t first = 0, second = 0;
  if (bucket) {
    const uint32_t* at = bucket->data();
    const std::vector<Clause*>& all = set->clauses;
    while (first < end && !usable(all[at[first]])) ++first;
    if (first == end) return false;
    second = first + 1;
    while (second < end && !usable(all[at[second]])) ++second;
  } else {
    Clause* const* all = set->clauses.data();
    while (first < end && !usable(all[first])) ++first;
    if (first == end) return false;
    second = first + 1;
    while (second < end && !usable(all[second])) ++second;
  }
  auto clause_at = [&](uint32_t pos) { return set->clauses[bucket ? (*bucket)[pos] : pos]; };
  auto height = static_cast<uint32_t>(choices_.size());
  if (second < end) {
    push_choice(ChoiceKind::Clauses, pc_);
    Choice& c = choices_.back();
    c.nargs = static_cast<uint8_t>(n);
    argstack_.insert(argstack_.end(), args_, args_ + n);
    c.set = set;
    c.bucket = bucket;
    c.pos = second;
    c.end = end;
    c.gen = gen;
    c.depth = depth_;
  }
  return enter(clause_at(first), height, pc_);
}

bool Machine::call_pending() {
  while (pending_) {
    const Instr* i = pending_;
    pending_ = nullptr;
    if (!call(i->pred, i->nargs)) return false;
  }
  return true;
}

bool Machine::call_native(Predicate* p, int n) {
  uint32_t base = h.alloc(static_cast<uint32_t>(n));
  std::copy(args_, args_ + n, h.cells() + base);
  PredicateCall call(*this, base, n);
  Answers answers = p->native(call);
  if (!answers) return false;
  push_choice(ChoiceKind::Native, pc_);
  choices_.back().nargs = static_cast<uint8_t>(n);
  choices_.back().pos = base;
  natives_.push_back(std::move(answers));
  if (retry_native(choices_.back())) return true;
  pop_choice();
  return false;
}

bool Machine::retry_native(Choice& c) {
  PredicateCall call(*this, c.pos, c.nargs);
  call.trail_mark_ = h.trail_size();
  call.heap_mark_ = h.top();
  // The choicepoint sits just above the arguments, so every binding an answer makes is
  // trailed and undone before the next answer.
  Answers& answers = natives_[c.natives];
  if (answers(call)) return true;
  h.undo_to(call.trail_mark_);
  h.reset_top(call.heap_mark_);
  return false;
}

bool Machine::meta_call(const Instr* i, uint32_t fb) {
  Cell goal = h.deref(put(&i->args[0], fb));
  if (is_ref(goal))
    signal_error(*cx_, cx_->rt.sym.error, "Prolog: call: the goal is an unbound variable");
  std::unordered_map<uint32_t, Value> vnames;
  StackMark mark(*cx_);
  Value g = cx_->push(h.to_lisp(*cx_, goal, vnames));
  if (i->nargs > 1) {
    std::vector<Value> parts;
    if (g.is_cons())
      parts = list_to_vector(*cx_, g);
    else
      parts.push_back(g);
    for (int k = 1; k < i->nargs; ++k)
      parts.push_back(h.to_lisp(*cx_, put(&i->args[k], fb), vnames));
    g = vector_to_list(cx_->rt, parts.data(), parts.size());
  }
  VarNames names;
  transients_.emplace_back(compile_goal(*cx_, *db_, g, false, {}, &names));
  const Clause* c = transients_.back().get();
  uint32_t cfb = h.alloc(c->nvars);
  for (uint32_t k = 0; k < c->nvars; ++k) h.at(cfb + k) = make_ref(cfb + k);
  for (auto& [index, sym] : vnames)
    for (auto& [s, n] : names)
      if (s == sym) h.at(cfb + n) = make_ref(index);
  depth_ = frames_[cur_].depth;
  push_frame(pc_, cfb, static_cast<uint32_t>(choices_.size()), nullptr);
  pc_ = c->code.data();
  return true;
}

void Machine::findall_end(const Instr* i, uint32_t fb, bool* ok) {
  TermCopies& col = collectors_.back();
  auto ncells = static_cast<uint32_t>(col.cells.size());
  uint32_t base = h.alloc(ncells);
  for (uint32_t k = 0; k < ncells; ++k) h.at(base + k) = TermCopies::relocate(col.cells[k], base);
  auto n = static_cast<uint32_t>(col.roots.size());
  uint32_t list = h.alloc(2 * n);
  for (uint32_t k = 0; k < n; ++k) {
    h.at(list + 2 * k) = TermCopies::relocate(col.roots[k], base);
    h.at(list + 2 * k + 1) = k + 1 < n ? make_cons(list + 2 * k + 2) : atom_cell(Value::nil());
  }
  Cell result = n ? make_cons(list) : atom_cell(Value::nil());
  collectors_.pop_back();
  *ok = h.unify(put(&i->args[0], fb), result);
}

Value Machine::current_goal() {
  if (!goal_ || !goal_->pred) return Value::nil();
  StackMark mark(*cx_);
  Value head = cx_->push(cx_->rt.cons(goal_->pred->name, Value::nil()));
  Value tail = head;
  for (int k = 0; k < goal_->nargs; ++k) {
    Value cell = cx_->rt.cons(h.to_lisp(*cx_, args_[k]), Value::nil());
    tail.as<Cons>()->cdr = cell;
    tail = cell;
  }
  return head;
}

bool Machine::run() {
  bool ok = !pending_ || call_pending();  // a clause entered by backtrack() may leave a call
  for (;;) {
    while (!ok) {
      if (!backtrack()) return false;
      ok = !pending_ || call_pending();
    }
    const Instr* i = pc_++;
    uint32_t fb = frames_[cur_].fb;
    switch (i->op) {
      case Op::Call:
        goal_ = i;
        for (int k = 0; k < i->nargs; ++k) args_[k] = put_arg(&i->args[k], fb);
        depth_ = frames_[cur_].depth;
        if (pc_->op == Op::Proceed && poppable(cur_)) {
          // Last call: the callee returns straight to our caller, so proof depth in tail
          // position costs no frames (depth_ still counts it, for the depth limit).
          const Frame& f = frames_[cur_];
          pc_ = f.ret;
          cur_ = f.parent;
          frames_.pop_back();
        }
        ok = call(i->pred, i->nargs) && (!pending_ || call_pending());
        break;
      case Op::Meta:
        ok = meta_call(i, fb);
        break;
      case Op::Cut:
        cut_to(frames_[cur_].cut_b);
        break;
      case Op::Mark:
        h.at(fb + i->a) = atom_cell(Value::fixnum(static_cast<int64_t>(choices_.size())));
        break;
      case Op::CutTo:
        cut_to(static_cast<uint32_t>(atom_value(h.at(fb + i->a)).as_fixnum()));
        break;
      case Op::SoftCut: {
        auto height = static_cast<size_t>(atom_value(h.at(fb + i->a)).as_fixnum());
        if (height < choices_.size()) choices_[height].disabled = true;
        break;
      }
      case Op::Try:
        push_choice(ChoiceKind::Alternative, i + i->a);
        break;
      case Op::Jump:
        pc_ = i + i->a;
        break;
      case Op::Fail:
        ok = false;
        break;
      case Op::Proceed: {
        const Frame& f = frames_[cur_];
        pc_ = f.ret;
        uint32_t parent = f.parent;
        // A frame made after the newest choicepoint can never be resumed again.
        if (cur_ + 1 == frames_.size() && (choices_.empty() || cur_ >= choices_.back().frames))
          frames_.pop_back();
        cur_ = parent;
        break;
      }
      case Op::Halt:
        return true;
      case Op::FindallBegin:
        h.at(fb + i->a) = atom_cell(Value::fixnum(static_cast<int64_t>(collectors_.size())));
        collectors_.emplace_back();
        break;
      case Op::FindallAdd: {
        auto k = static_cast<size_t>(atom_value(h.at(fb + i->a)).as_fixnum());
        collectors_[k].add(h, put_arg(&i->args[0], fb));
        break;
      }
      case Op::FindallEnd:
        findall_end(i, fb, &ok);
        break;
    }
  }
}

// --- native predicate calls (native_predicates.hpp)

bool PredicateCall::bound(int i) const { return !m_.h.is_unbound(m_.h.deref(m_.h.at(args_ + i))); }
bool PredicateCall::ground(int i) const { return m_.h.ground(m_.h.at(args_ + i)); }
Value PredicateCall::arg(int i) const { return m_.h.to_lisp(*m_.cx_, m_.h.at(args_ + i)); }
Ctx& PredicateCall::cx() const { return *m_.cx_; }

bool PredicateCall::unify(int i, Value v) {
  Cell c = m_.h.from_lisp(*m_.cx_, v);
  if (m_.h.unify(m_.h.at(args_ + i), c)) return true;
  m_.h.undo_to(trail_mark_);
  m_.h.reset_top(heap_mark_);
  return false;
}

}  // namespace arplan::prolog
