// The deterministic builtins: unification and term tests, escapes to Lisp (lisp-fun,
// lisp-pred, format, lisp-type, generate-values, assert-type, string-concat), list helpers,
// sorting, the bagof/setof and every/filter-bindings helpers, and assert/retract. Each is a
// C++ function over store cells; a false return is failure.
#include "reasoning/prolog/builtins.hpp"

#include <algorithm>

#include "runtime/printer.hpp"

namespace arplan::prolog {

void goal_error(Machine& m, Symbol* type, const std::string& what) {
  Ctx& cx = m.cx();
  std::string goal = print_to_string(cx, m.current_goal());
  signal_error(cx, type, "Prolog goal " + goal + ": " + what);
}

bool list_elements(Machine& m, Cell list, std::vector<Cell>* out) {
  Cell c = m.h.deref(list);
  while (is_cons(c)) {
    out->push_back(m.h.at(cell_index(c)));
    c = m.h.deref(m.h.at(cell_index(c) + 1));
  }
  return c == atom_cell(Value::nil());
}

Cell make_list(Machine& m, const std::vector<Cell>& items) {
  if (items.empty()) return atom_cell(Value::nil());
  auto n = static_cast<uint32_t>(items.size());
  uint32_t base = m.h.alloc(2 * n);
  for (uint32_t k = 0; k < n; ++k) {
    m.h.at(base + 2 * k) = items[k];
    m.h.at(base + 2 * k + 1) = k + 1 < n ? make_cons(base + 2 * k + 2) : atom_cell(Value::nil());
  }
  return make_cons(base);
}

namespace {

// --- unification and term tests

// = and CRAM's == (the fact (== ?x ?x)) are both unification.
bool unify_(Machine& m, const Cell* a, int) { return m.h.unify(a[0], a[1]); }
// ISO's ==, under a name of its own: variables are identical only to themselves.
bool identical_(Machine& m, const Cell* a, int) { return m.h.identical(a[0], a[1]); }
bool bound_(Machine& m, const Cell* a, int) { return !is_ref(m.h.deref(a[0])); }
bool ground_(Machine& m, const Cell* a, int) { return m.h.ground(a[0]); }

// CRAM's equal: Lisp's equal when both sides are ground (so 1 and 1.0 differ, strings
// compare by content), unification otherwise.
bool lisp_equal_(Machine& m, const Cell* a, int) {
  if (!m.h.ground(a[0]) || !m.h.ground(a[1])) return m.h.unify(a[0], a[1]);
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value x = cx.push(m.to_lisp(a[0]));
  Value y = cx.push(m.to_lisp(a[1]));
  return equal(cx, x, y);
}

// --- escapes to Lisp

Value function_of(Machine& m, Cell f) {
  Value v = m.to_lisp(f);
  if (is_function(v)) return v;
  if (v.is(Type::Symbol) && is_function(v.as<Symbol>()->value)) return v.as<Symbol>()->value;
  goal_error(m, m.cx().rt.sym.undefined_function,
             print_to_string(m.cx(), v) + " is not a Lisp function");
}

// Calls the function in a[0] on a[1..n), leaving the arguments rooted on the value stack.
Value call_lisp(Machine& m, const Cell* a, int n) {
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value fn = cx.push(function_of(m, a[0]));
  Value* argv = cx.sp;
  for (int k = 1; k < n; ++k) cx.push(m.to_lisp(a[k]));
  return cx.call(fn, argv, n - 1);
}

bool lisp_fun_(Machine& m, const Cell* a, int n) {
  Value r = call_lisp(m, a, n - 1);
  return m.h.unify(a[n - 1], m.from_lisp(r));
}

// Calls (FUNCTION ARGS...) given as cells and unifies the result with `result`.
bool lisp_fun_of(Machine& m, const std::vector<Cell>& call, Cell result) {
  Value r = call_lisp(m, call.data(), static_cast<int>(call.size()));
  return m.h.unify(result, m.from_lisp(r));
}

bool lisp_pred_(Machine& m, const Cell* a, int n) { return call_lisp(m, a, n).truthy(); }

bool format_(Machine& m, const Cell* a, int n) {
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value* argv = cx.sp;
  cx.push(Value::object(cx.rt.sym.t));
  for (int k = 0; k < n; ++k) cx.push(m.to_lisp(a[k]));
  cx.call(cx.rt.intern("format")->value, argv, n + 1);
  return true;
}

Value call_named(Machine& m, const char* fn, std::initializer_list<Value> args) {
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value* argv = cx.sp;
  for (Value v : args) cx.push(v);
  return cx.call(cx.rt.intern(fn)->value, argv, static_cast<int>(args.size()));
}

bool is_of_type(Machine& m, Cell object, Cell type) {
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value x = cx.push(m.to_lisp(object));
  return call_named(m, "typep", {x, m.to_lisp(type)}).truthy();
}

// As CRAM's: (lisp-type OBJECT ?type) binds type-of; with the type given it is typep, so an
// object is of its supertypes too. An unbound object has no type.
bool lisp_type_(Machine& m, const Cell* a, int) {
  if (is_ref(m.h.deref(a[0]))) return false;
  if (m.h.ground(a[0]) && m.h.ground(a[1])) return is_of_type(m, a[0], a[1]);
  if (!is_ref(m.h.deref(a[1]))) return false;
  Value type = call_named(m, "type-of", {m.to_lisp(a[0])});
  return m.h.unify(a[1], m.from_lisp(type));
}

// (assert-type OBJECT TYPE TAG): CRAM's type assertion in rules. CRAM checks only under
// *break-on-lisp-errors*; Lisp errors always travel out of this engine, so it always checks.
bool assert_type_(Machine& m, const Cell* a, int) {
  if (is_of_type(m, a[0], a[1])) return true;
  Ctx& cx = m.cx();
  signal_error(cx, cx.rt.sym.type_error,
               "[" + print_to_string(cx, m.to_lisp(a[2]), false) +
                   "]: " + print_to_string(cx, m.to_lisp(a[0])) + " had to be of type " +
                   print_to_string(cx, m.to_lisp(a[1])));
}

// (generate-values ?values (FUNCTION ARGS...)): calls the generator and binds its result.
bool generate_values_(Machine& m, const Cell* a, int) {
  std::vector<Cell> call;
  Cell g = m.h.deref(a[1]);
  if (!is_cons(g) || !list_elements(m, g, &call))
    goal_error(m, m.cx().rt.sym.type_error, "expected a generator call (FUNCTION ARGS...)");
  return lisp_fun_of(m, call, a[0]);
}

// (string-concat S1 S2 ?s): CRAM concatenates bound strings and refuses to split one.
bool string_concat_(Machine& m, const Cell* a, int) {
  if (is_ref(m.h.deref(a[0])) || is_ref(m.h.deref(a[1])))
    goal_error(m, m.cx().rt.sym.error, "both strings must be bound (splitting is not supported)");
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value x = cx.push(m.to_lisp(a[0]));
  Value y = cx.push(m.to_lisp(a[1]));
  Value s = call_named(m, "concatenate", {Value::object(cx.rt.intern("string")), x, y});
  return m.h.unify(a[2], m.from_lisp(s));
}

// --- lists

bool length_(Machine& m, const Cell* a, int) {
  int64_t count = 0;
  Cell c = m.h.deref(a[0]);
  while (is_cons(c)) {
    ++count;
    c = m.h.deref(m.h.at(cell_index(c) + 1));
  }
  if (c == atom_cell(Value::nil())) return m.h.unify(a[1], atom_cell(Value::fixnum(count)));
  if (!is_ref(c)) return false;
  Cell n = m.h.deref(a[1]);
  if (is_ref(n)) goal_error(m, m.cx().rt.sym.error, "the list is partial and the length unbound");
  Value v = atom_value(n);
  if (!v.is_fixnum() || v.as_fixnum() < count) return false;
  std::vector<Cell> fresh;
  for (int64_t k = count; k < v.as_fixnum(); ++k) fresh.push_back(make_ref(m.h.new_var()));
  return m.h.unify(c, make_list(m, fresh));
}

bool nth_(Machine& m, const Cell* a, int) {
  Value i = atom_value(m.h.deref(a[0]));
  if (!i.is_fixnum()) goal_error(m, m.cx().rt.sym.type_error, "the index is not an integer");
  int64_t k = i.as_fixnum();
  if (k < 0) return false;
  Cell c = m.h.deref(a[1]);
  while (is_cons(c)) {
    if (k-- == 0) return m.h.unify(m.h.at(cell_index(c)), a[2]);
    c = m.h.deref(m.h.at(cell_index(c) + 1));
  }
  return false;
}

// (take N LIST ?prefix): the first N elements, or all of a shorter list, as CRAM's lazy-take.
bool take_(Machine& m, const Cell* a, int) {
  Value n = atom_value(m.h.deref(a[0]));
  if (!n.is_fixnum()) goal_error(m, m.cx().rt.sym.type_error, "the count is not an integer");
  std::vector<Cell> prefix;
  Cell c = m.h.deref(a[1]);
  for (int64_t k = n.as_fixnum(); k > 0 && is_cons(c); --k) {
    prefix.push_back(m.h.at(cell_index(c)));
    c = m.h.deref(m.h.at(cell_index(c) + 1));
  }
  return m.h.unify(a[2], make_list(m, prefix));
}

bool sort_(Machine& m, const Cell* a, int) {
  std::vector<Cell> items;
  if (!list_elements(m, a[0], &items))
    goal_error(m, m.cx().rt.sym.type_error, "expected a proper list");
  std::stable_sort(items.begin(), items.end(),
                   [&](Cell x, Cell y) { return m.h.compare(x, y) < 0; });
  items.erase(std::unique(items.begin(), items.end(),
                          [&](Cell x, Cell y) { return m.h.compare(x, y) == 0; }),
              items.end());
  return m.h.unify(a[1], make_list(m, items));
}

// (sort ?list PREDICATE ?sorted): Lisp's stable-sort with a Lisp predicate, duplicates kept.
bool sort_by_(Machine& m, const Cell* a, int) {
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value* argv = cx.sp;
  cx.push(m.to_lisp(a[0]));
  cx.push(function_of(m, a[1]));
  Value sorted = cx.call(cx.rt.intern("stable-sort")->value, argv, 2);
  return m.h.unify(a[2], m.from_lisp(sorted));
}

// --- bagof/setof: (%bagof-split T G ?witness ?goal) strips ^ from G and lists the free
// variables of G that are neither in T nor quantified; (%bagof-groups PAIRS ?groups) groups
// (witness . template) pairs by witness into (witness . templates), sorted by witness.

void variables_of(Machine& m, Cell t, std::vector<uint32_t>* out) {
  std::vector<Cell> todo{t};
  while (!todo.empty()) {
    Cell c = m.h.deref(todo.back());
    todo.pop_back();
    if (is_ref(c)) {
      if (std::find(out->begin(), out->end(), cell_index(c)) == out->end())
        out->push_back(cell_index(c));
    } else if (is_cons(c)) {
      todo.push_back(m.h.at(cell_index(c) + 1));
      todo.push_back(m.h.at(cell_index(c)));
    }
  }
}

bool bagof_split_(Machine& m, const Cell* a, int) {
  std::vector<uint32_t> bound;
  variables_of(m, a[0], &bound);
  Cell g = m.h.deref(a[1]);
  Value caret = Value::object(m.cx().rt.intern("^"));
  for (;;) {
    std::vector<Cell> parts;
    if (!is_cons(g) || !list_elements(m, g, &parts) || parts.size() != 3 ||
        m.h.deref(parts[0]) != atom_cell(caret))
      break;
    variables_of(m, parts[1], &bound);
    g = m.h.deref(parts[2]);
  }
  std::vector<uint32_t> in_goal;
  variables_of(m, g, &in_goal);
  std::vector<Cell> witness;
  for (uint32_t v : in_goal)
    if (std::find(bound.begin(), bound.end(), v) == bound.end()) witness.push_back(make_ref(v));
  return m.h.unify(a[2], make_list(m, witness)) && m.h.unify(a[3], g);
}

bool bagof_groups_(Machine& m, const Cell* a, int) {
  std::vector<Cell> pairs;
  if (!list_elements(m, a[0], &pairs)) return false;
  auto key = [&](Cell p) { return m.h.at(cell_index(m.h.deref(p))); };
  auto value = [&](Cell p) { return m.h.at(cell_index(m.h.deref(p)) + 1); };
  std::stable_sort(pairs.begin(), pairs.end(),
                   [&](Cell x, Cell y) { return m.h.compare(key(x), key(y)) < 0; });
  std::vector<Cell> groups;
  for (size_t i = 0; i < pairs.size();) {
    size_t j = i;
    std::vector<Cell> members;
    while (j < pairs.size() && m.h.compare(key(pairs[i]), key(pairs[j])) == 0)
      members.push_back(value(pairs[j++]));
    Cell list = make_list(m, members);
    uint32_t g = m.h.alloc(2);
    m.h.at(g) = key(pairs[i]);
    m.h.at(g + 1) = list;
    groups.push_back(make_cons(g));
    i = j;
  }
  return m.h.unify(a[1], make_list(m, groups));
}

// --- every and filter-bindings

// A copy of t in the store in which each variable with an entry in `map` becomes that entry;
// other variables become fresh ones when `rename` is set and stay shared otherwise. The walk
// keeps its own stack, so long lists need no C stack.
Cell copy_term(Machine& m, Cell t, std::unordered_map<uint32_t, Cell>& map, bool rename) {
  uint32_t root = m.h.alloc(1);
  std::vector<std::pair<Cell, uint32_t>> todo{{t, root}};  // (source, destination cell)
  while (!todo.empty()) {
    auto [src, dst] = todo.back();
    todo.pop_back();
    Cell c = m.h.deref(src);
    if (is_ref(c)) {
      uint32_t var = cell_index(c);
      auto it = map.find(var);
      if (it != map.end()) {
        c = it->second;
      } else if (rename) {
        c = make_ref(m.h.new_var());
        map.emplace(var, c);
      }
    } else if (is_cons(c)) {
      uint32_t pair = m.h.alloc(2);
      todo.emplace_back(m.h.at(cell_index(c) + 1), pair + 1);
      todo.emplace_back(m.h.at(cell_index(c)), pair);
      c = make_cons(pair);
    }
    m.h.at(dst) = c;
  }
  return m.h.at(root);
}

// (%copy-term T ?copy): T with every variable renamed, for filter-bindings.
bool copy_term_(Machine& m, const Cell* a, int) {
  std::unordered_map<uint32_t, Cell> map;
  return m.h.unify(a[1], copy_term(m, a[0], map, true));
}

// (%term-variables T ?vars): the unbound variables of T, each once, in order.
bool term_variables_(Machine& m, const Cell* a, int) {
  std::vector<uint32_t> vars;
  variables_of(m, a[0], &vars);
  std::vector<Cell> refs;
  for (uint32_t v : vars) refs.push_back(make_ref(v));
  return m.h.unify(a[1], make_list(m, refs));
}

// (%instance VARS PATTERN VALUES ?goal): PATTERN with each of VARS replaced by the value at
// its place in VALUES; other variables stay shared, so every's pattern keeps them constant.
bool instance_(Machine& m, const Cell* a, int) {
  std::vector<Cell> vars, values;
  if (!list_elements(m, a[0], &vars) || !list_elements(m, a[2], &values) ||
      vars.size() != values.size())
    return false;
  std::unordered_map<uint32_t, Cell> map;
  for (size_t k = 0; k < vars.size(); ++k) map.emplace(cell_index(m.h.deref(vars[k])), values[k]);
  return m.h.unify(a[3], copy_term(m, a[1], map, false));
}

// --- assert and retract (dynamic predicates only)

// Splits a clause term (HEAD) or (<- HEAD BODY...) into Lisp head and body.
void clause_parts(Machine& m, Cell term, Value* head, Value* body) {
  Value t = m.to_lisp(term);
  if (t.is_cons() && t.as<Cons>()->car == m.db().sym.rule && t.as<Cons>()->cdr.is_cons()) {
    *head = t.as<Cons>()->cdr.as<Cons>()->car;
    *body = t.as<Cons>()->cdr.as<Cons>()->cdr;
  } else {
    *head = t;
    *body = Value::nil();
  }
}

bool assert_at(Machine& m, const Cell* a, bool at_end) {
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value head, body;
  clause_parts(m, a[0], &head, &body);
  cx.push(head);
  cx.push(body);
  m.db().assert_clause(cx, compile_clause(cx, m.db(), head, body), at_end);
  return true;
}
bool assertz_(Machine& m, const Cell* a, int) { return assert_at(m, a, true); }
bool asserta_(Machine& m, const Cell* a, int) { return assert_at(m, a, false); }

// The predicate and argument cells of a head term in the store.
Predicate* head_predicate(Machine& m, Cell term, std::vector<Cell>* args) {
  Cell t = m.h.deref(term);
  if (is_cons(t) && m.h.deref(m.h.at(cell_index(t))) == atom_cell(m.db().sym.rule)) {
    std::vector<Cell> parts;
    if (list_elements(m, t, &parts) && parts.size() >= 2) t = m.h.deref(parts[1]);
  }
  Value name = is_cons(t) ? atom_value(m.h.deref(m.h.at(cell_index(t)))) : atom_value(t);
  if (is_ref(t) || !name.is(Type::Symbol) || name.is_nil())
    goal_error(m, m.cx().rt.sym.type_error, "expected a clause head (name args...)");
  if (is_cons(t) && !list_elements(m, m.h.at(cell_index(t) + 1), args))
    goal_error(m, m.cx().rt.sym.type_error, "the clause head is not a proper list");
  return m.db().find(name, static_cast<int>(args->size()));
}

bool retract_(Machine& m, const Cell* a, int) {
  std::vector<Cell> args;
  Predicate* p = head_predicate(m, a[0], &args);
  if (!p || !p->set) return false;
  m.db().check_dynamic(m.cx(), p, "retract from");
  uint64_t gen = m.db().generation;
  for (Clause* c : p->set->clauses)
    if (c->alive_at(gen) && m.match_head(c, args.data())) {
      m.db().erase(c);
      return true;
    }
  return false;
}

bool retractall_(Machine& m, const Cell* a, int) {
  std::vector<Cell> args;
  Predicate* p = head_predicate(m, a[0], &args);
  if (!p) return true;
  m.db().check_dynamic(m.cx(), p, "retract from");
  p->dynamic = true;
  if (!p->set) return true;
  uint64_t gen = m.db().generation;
  size_t trail = m.h.trail_size();
  uint32_t top = m.h.top(), boundary = m.h.boundary;
  m.h.boundary = top;
  for (Clause* c : p->set->clauses) {
    if (c->alive_at(gen) && m.match_head(c, args.data())) m.db().erase(c);
    m.h.undo_to(trail);
    m.h.reset_top(top);
  }
  m.h.boundary = boundary;
  return true;
}

}  // namespace

void install_builtins(Database& db) {
  db.define_builtin("=", 2, unify_);
  db.define_builtin("==", 2, unify_);
  db.define_builtin("identical", 2, identical_);
  db.define_builtin("equal", 2, lisp_equal_);
  db.define_builtin("bound", 1, bound_);
  db.define_builtin("ground", 1, ground_);
  for (int n = 1; n <= 16; ++n) {
    if (n >= 2) db.define_builtin("lisp-fun", n, lisp_fun_);
    db.define_builtin("lisp-pred", n, lisp_pred_);
    db.define_builtin("format", n, format_);
  }
  db.define_builtin("lisp-type", 2, lisp_type_);
  db.define_builtin("assert-type", 3, assert_type_);
  db.define_builtin("generate-values", 2, generate_values_);
  db.define_builtin("string-concat", 3, string_concat_);
  db.define_builtin("take", 3, take_);
  db.define_builtin("length", 2, length_);
  db.define_builtin("%nth", 3, nth_);
  db.define_builtin("sort", 2, sort_);
  db.define_builtin("sort", 3, sort_by_);
  db.define_builtin("%bagof-split", 4, bagof_split_);
  db.define_builtin("%bagof-groups", 2, bagof_groups_);
  db.define_builtin("%copy-term", 2, copy_term_);
  db.define_builtin("%term-variables", 2, term_variables_);
  db.define_builtin("%instance", 4, instance_);
  db.define_builtin("assert", 1, assertz_);
  db.define_builtin("assertz", 1, assertz_);
  db.define_builtin("asserta", 1, asserta_);
  db.define_builtin("retract", 1, retract_);
  db.define_builtin("retractall", 1, retractall_);
  install_arithmetic(db);
}

}  // namespace arplan::prolog
