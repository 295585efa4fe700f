// Arithmetic for the solver: `is`, the comparisons < > <= >= /= and max/min over a list.
// Fixnum + - * run inline, because loops such as queens spend most of their inferences here;
// everything else is handed to the Lisp function of the same name.
#include <cmath>

#include "reasoning/prolog/builtins.hpp"
#include "runtime/printer.hpp"

namespace arplan::prolog {

namespace {

Value number_or_error(Machine& m, Cell c) {
  Value v = atom_value(c);
  if (!v.is_number())
    goal_error(m, m.cx().rt.sym.type_error,
               "expected a number, got " + print_to_string(m.cx(), m.to_lisp(c)));
  return v;
}

// Fixnum fast path for + - *; false when an operand is not a fixnum or the result overflows.
bool fixnum_op(const Database& db, Value op, int64_t a, int64_t b, int64_t* r) {
  bool overflow;
  if (op == db.sym.plus)
    overflow = __builtin_add_overflow(a, b, r);
  else if (op == db.sym.minus)
    overflow = __builtin_sub_overflow(a, b, r);
  else if (op == db.sym.times)
    overflow = __builtin_mul_overflow(a, b, r);
  else
    return false;
  return !overflow && fits_fixnum(*r);
}

int compare_numbers(Machine& m, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum())
    return a.as_fixnum() < b.as_fixnum() ? -1 : a.as_fixnum() > b.as_fixnum();
  double x = as_double(m.cx(), a), y = as_double(m.cx(), b);
  return x < y ? -1 : x > y;
}

bool less(int r) { return r < 0; }
bool greater(int r) { return r > 0; }
bool at_most(int r) { return r <= 0; }
bool at_least(int r) { return r >= 0; }
bool differs(int r) { return r != 0; }

template <bool (*Holds)(int)>
bool comparison(Machine& m, const Cell* a, int) {
  Ctx& cx = m.cx();
  StackMark mark(cx);
  Value x = cx.push(evaluate(m, a[0]));
  Value y = evaluate(m, a[1]);
  return Holds(compare_numbers(m, x, y));
}

bool is_(Machine& m, const Cell* a, int) {
  Value v = evaluate(m, a[1]);
  return m.h.unify(a[0], atom_cell(v));
}

bool extremum(Machine& m, const Cell* a, int sign) {
  std::vector<Cell> items;
  if (!list_elements(m, a[0], &items))
    goal_error(m, m.cx().rt.sym.type_error, "expected a proper list of numbers");
  if (items.empty()) return false;
  Value best = number_or_error(m, m.h.deref(items[0]));
  for (Cell c : items) {
    Value v = number_or_error(m, m.h.deref(c));
    if (compare_numbers(m, v, best) * sign > 0) best = v;
  }
  return m.h.unify(a[1], atom_cell(best));
}

}  // namespace

Value evaluate(Machine& m, Cell expr) {
  Ctx& cx = m.cx();
  Cell c = m.h.deref(expr);
  if (is_ref(c)) goal_error(m, cx.rt.sym.error, "an arithmetic argument is an unbound variable");
  if (!is_cons(c)) return number_or_error(m, c);
  Value op = atom_value(m.h.deref(m.h.at(cell_index(c))));
  if (!op.is(Type::Symbol))
    goal_error(
        m, cx.rt.sym.type_error,
        "expected an arithmetic expression (op args...), got " + print_to_string(cx, m.to_lisp(c)));
  std::vector<Cell> args;
  if (!list_elements(m, m.h.at(cell_index(c) + 1), &args))
    goal_error(m, cx.rt.sym.type_error, "an arithmetic expression's arguments are not a list");
  cx.check_c_stack();
  StackMark mark(cx);
  Value* argv = cx.sp;
  for (Cell a : args) cx.push(evaluate(m, a));
  auto* sym = op.as<Symbol>();
  if (args.size() == 2 && argv[0].is_fixnum() && argv[1].is_fixnum()) {
    int64_t r;
    if (fixnum_op(m.db(), op, argv[0].as_fixnum(), argv[1].as_fixnum(), &r))
      return Value::fixnum(r);
  }
  if (!is_function(sym->value))
    goal_error(m, cx.rt.sym.undefined_function,
               "arithmetic: " + sym->name + " is not a Lisp function");
  Value r = cx.call(sym->value, argv, static_cast<int>(args.size()));
  if (!r.is_number())
    goal_error(
        m, cx.rt.sym.type_error,
        "arithmetic: " + sym->name + " returned " + print_to_string(cx, r) + ", not a number");
  return r;
}

void install_arithmetic(Database& db) {
  db.define_builtin("is", 2, is_);
  db.define_builtin("<", 2, comparison<less>);
  db.define_builtin(">", 2, comparison<greater>);
  db.define_builtin("<=", 2, comparison<at_most>);
  db.define_builtin(">=", 2, comparison<at_least>);
  db.define_builtin("/=", 2, comparison<differs>);
  db.define_builtin("max", 2, [](Machine& m, const Cell* a, int) { return extremum(m, a, 1); });
  db.define_builtin("min", 2, [](Machine& m, const Cell* a, int) { return extremum(m, a, -1); });
}

}  // namespace arplan::prolog
