// The Lisp face of the engine: (prolog QUERY [BINDINGS] [:occurs-check B] [:depth-limit N]),
// the lazy lists it returns, %def-fact-group behind the def-fact-group macro, and
// install_prolog. A lazy list is an ordinary cons whose cdr is, until forced, a lazy-answers
// object holding the suspended solver; forcing it computes one more solution and replaces
// the cdr, so car, cdr, dolist and print work on the part already computed.
#include <memory>
#include <stdexcept>

#include "reasoning/prolog/builtins.hpp"
#include "reasoning/prolog/database.hpp"
#include "reasoning/prolog/machine.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "runtime/eval.hpp"
#include "runtime/fiber.hpp"

namespace arplan {

namespace prolog {

extern const char* const kPrologLispSource;

namespace {

constexpr const char* kDatabaseSymbol = "%prolog-database";

struct DatabaseHolder {
  std::shared_ptr<Database> db;
};
const ForeignClass kDatabaseClass{
    "prolog-database",
    [](void* data, Marker& m) { static_cast<DatabaseHolder*>(data)->db->trace(m); },
    [](void* data) { delete static_cast<DatabaseHolder*>(data); }};

struct LazyTail {
  std::shared_ptr<Machine> machine;  // null once forced
  Value memo;                        // the forced rest of the list
};
const ForeignClass kLazyTailClass{
    "lazy-answers", [](void* data, Marker& m) { m.mark(static_cast<LazyTail*>(data)->memo); },
    [](void* data) { delete static_cast<LazyTail*>(data); }};

bool is_lazy_tail(Value v) {
  return v.is(Type::Foreign) && v.as<Foreign>()->cls == &kLazyTailClass;
}

// The next answer as a list cell whose cdr is the lazy rest, or nil.
Value next_cell(Ctx& cx, const std::shared_ptr<Machine>& m) {
  Value answer;
  if (!m->next(cx, &answer)) return Value::nil();
  StackMark mark(cx);
  cx.push(answer);
  Value tail = cx.rt.make_foreign(&kLazyTailClass, new LazyTail{m, Value::nil()});
  return cx.rt.cons(answer, tail);
}

Value force(Ctx& cx, Value tail) {
  auto* t = static_cast<LazyTail*>(tail.as<Foreign>()->data);
  if (t->machine) {
    std::shared_ptr<Machine> m = t->machine;
    t->memo = next_cell(cx, m);
    t->machine.reset();
  }
  return t->memo;
}

// A lazy list or a forced part of one: a cons, nil, or a bare lazy-answers object.
Value resolve(Ctx& cx, Value v) {
  if (is_lazy_tail(v)) v = force(cx, v);
  if (!v.is_list()) type_error(cx, v, "a lazy list");
  return v;
}

Value lazy_car(Ctx& cx, const Value* args, int) { return car(resolve(cx, args[0])); }

Value lazy_cdr(Ctx& cx, const Value* args, int) {
  Value list = resolve(cx, args[0]);
  if (list.is_nil()) return list;
  Value d = list.as<Cons>()->cdr;
  if (!is_lazy_tail(d)) return d;
  Value rest = force(cx, d);
  list.as<Cons>()->cdr = rest;
  return rest;
}

Value force_ll(Ctx& cx, const Value* args, int) {
  StackMark mark(cx);
  Value list = cx.push(resolve(cx, args[0]));
  for (Value v = list; v.is_cons(); v = v.as<Cons>()->cdr) {
    Value d = v.as<Cons>()->cdr;
    if (is_lazy_tail(d)) v.as<Cons>()->cdr = force(cx, d);
  }
  return list;
}

Value prolog_(Ctx& cx, const Value* args, int nargs) {
  Runtime& rt = cx.rt;
  QueryOptions options;
  options.occurs_check = cx.symbol_value(rt.intern("*prolog-occurs-check*")).truthy();
  Value limit = cx.symbol_value(rt.intern("*prolog-depth-limit*"));
  if (!limit.is_fixnum() || limit.as_fixnum() <= 0)
    type_error(cx, limit, "a positive integer in *prolog-depth-limit*");
  options.depth_limit = static_cast<size_t>(limit.as_fixnum());
  Value bindings = Value::nil();
  int k = 1;
  if (nargs > 1 && !(args[1].is(Type::Symbol) && args[1].as<Symbol>()->is_keyword()))
    bindings = args[k++];
  if (!bindings.is_list()) type_error(cx, bindings, "a bindings alist");
  for (; k < nargs; k += 2) {
    std::string_view key = symbol_name(args[k]);
    if (k + 1 >= nargs || !args[k].is(Type::Symbol) || !args[k].as<Symbol>()->is_keyword() ||
        (key != "occurs-check" && key != "depth-limit"))
      simple_error(
          cx, "prolog: expected :occurs-check BOOLEAN or :depth-limit N, got " + std::string(key));
    if (key == "occurs-check") options.occurs_check = args[k + 1].truthy();
    if (key == "depth-limit") {
      if (!args[k + 1].is_fixnum() || args[k + 1].as_fixnum() <= 0)
        type_error(cx, args[k + 1], "a positive integer depth limit");
      options.depth_limit = static_cast<size_t>(args[k + 1].as_fixnum());
    }
  }
  auto m = std::make_shared<Machine>(database_of(rt), options);
  m->start(cx, args[0], bindings);
  return next_cell(cx, m);
}

// (%def-fact-group NAME EXTENDABLE CLAUSES LIBRARY-P)
Value def_fact_group_(Ctx& cx, const Value* args, int) {
  Value name = args[0];
  if (!name.is(Type::Symbol) || name.is_nil()) type_error(cx, name, "a fact group name (a symbol)");
  std::vector<Value> extendable = list_to_vector(cx, args[1]);
  for (Value e : extendable)
    if (!e.is(Type::Symbol) || e.is_nil() || is_variable_symbol(e))
      type_error(cx, e, "an extendable predicate name (a symbol)");
  std::shared_ptr<Database> db = database_of(cx.rt);
  std::vector<std::unique_ptr<Clause>> compiled;
  for (Value form : list_to_vector(cx, args[2])) {
    if (!form.is_cons() || form.as<Cons>()->car != db->sym.rule || !form.as<Cons>()->cdr.is_cons())
      type_error(
          cx, form,
          "a clause (<- (HEAD ...) BODY...) in fact group " + std::string(symbol_name(name)));
    Value rest = form.as<Cons>()->cdr;
    compiled.emplace_back(compile_clause(cx, *db, rest.as<Cons>()->car, rest.as<Cons>()->cdr));
  }
  std::vector<Clause*> clauses;
  for (auto& c : compiled) clauses.push_back(c.release());
  db->define_group(cx, name, std::move(extendable), std::move(clauses), args[3].truthy());
  return name;
}

Value condition_type_p_(Ctx& cx, const Value* args, int) {
  return cx.rt.condition_type_p(args[0]) ? Value::object(cx.rt.sym.t) : Value::nil();
}

Value inferences_(Ctx& cx, const Value*, int) {
  return cx.rt.make_integer(cx, static_cast<int64_t>(Machine::inferences));
}

}  // namespace

std::shared_ptr<Database> database_of(Runtime& rt) {
  Value v = rt.intern(kDatabaseSymbol)->value;
  if (!v.is(Type::Foreign) || v.as<Foreign>()->cls != &kDatabaseClass)
    throw std::logic_error("the Prolog engine is not installed: call arplan::install_prolog");
  return static_cast<DatabaseHolder*>(v.as<Foreign>()->data)->db;
}

}  // namespace prolog

void install_prolog(Runtime& rt) {
  using namespace prolog;
  auto db = std::make_shared<Database>(rt);
  install_builtins(*db);
  install_native_library(*db);
  rt.define_global(kDatabaseSymbol, rt.make_foreign(&kDatabaseClass, new DatabaseHolder{db}));
  rt.define_special("*prolog-occurs-check*", Value::nil());
  rt.define_special("*prolog-depth-limit*", Value::fixnum(3'000'000));
  rt.define_native("prolog", prolog_, Arity::at_least(1),
                   "(prolog QUERY [BINDINGS] [:occurs-check B] [:depth-limit N]): a lazy list of "
                   "the query's solutions, each an alist ((?var . value) ...).");
  rt.define_native("lazy-car", lazy_car, 1, "The first element of a lazy list.");
  rt.define_native("lazy-cdr", lazy_cdr, 1,
                   "The rest of a lazy list, computing its next element if needed.");
  rt.define_native("force-ll", force_ll, 1,
                   "Computes every element of a lazy list; returns it as an ordinary list.");
  rt.define_native("%def-fact-group", def_fact_group_, 4,
                   "(%def-fact-group NAME EXTENDABLE CLAUSES LIBRARY-P): behind def-fact-group.");
  rt.define_native("%prolog-condition-type-p", condition_type_p_, 1,
                   "Whether a symbol names a condition type, for instance-of.");
  rt.define_native(
      "prolog-inferences", inferences_, 0,
      "The number of Prolog predicate calls made so far on this thread, for benchmarks.");
  run_on_main_stack(rt, [&] {
    eval_library_source(rt.main(), kPrologLispSource, "reasoning/prolog/prolog.lisp");
  });
}

}  // namespace arplan
