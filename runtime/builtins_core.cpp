// The evaluator's own natives: calling (funcall, apply), evaluation (eval, macroexpand),
// definitions (%defmacro, %defun, %defparameter), multiple values, conditions, catch/throw,
// load and the natives the sandbox refuses, and the fiber yield primitive. Special-operator
// symbols are marked here too.
#include <algorithm>
#include <string_view>
#include <vector>

#include "runtime/analyzer.hpp"
#include "runtime/eval.hpp"
#include "runtime/fiber.hpp"
#include "runtime/libraries.hpp"
#include "runtime/node_types.hpp"
#include "runtime/printer.hpp"

namespace arplan {

namespace {

Value t_or_nil(Ctx& cx, bool b) { return b ? Value::object(cx.rt.sym.t) : Value::nil(); }

Value native_funcall(Ctx& cx, const Value* args, int nargs) {
  Value f = args[0];
  if (f.is(Type::Symbol)) f = cx.symbol_value(f.as<Symbol>());
  return cx.call(f, args + 1, nargs - 1);
}

Value native_apply(Ctx& cx, const Value* args, int nargs) {
  Value f = args[0];
  if (f.is(Type::Symbol)) f = cx.symbol_value(f.as<Symbol>());
  StackMark mark(cx);
  Value* spread = cx.sp;
  for (int i = 1; i < nargs - 1; ++i) cx.push(args[i]);
  Value last = args[nargs - 1];
  if (nargs > 1) {
    for (Value p = last; !p.is_nil(); p = p.as<Cons>()->cdr) {
      if (!p.is_cons()) type_error(cx, last, "a proper list as the last argument to apply");
      cx.push(p.as<Cons>()->car);
    }
  }
  int n = static_cast<int>(cx.sp - spread);
  return cx.call(f, spread, n);
}

Value native_eval(Ctx& cx, const Value* args, int) { return eval_form(cx, args[0]); }

Value native_macroexpand_1(Ctx& cx, const Value* args, int) {
  bool expanded;
  Value r = macroexpand_1(cx, args[0], &expanded);
  cx.mv[0] = r;
  cx.mv[1] = t_or_nil(cx, expanded);
  cx.mv_count = 2;
  return r;
}

Value native_macroexpand(Ctx& cx, const Value* args, int) {
  StackMark mark(cx);
  Value& form = cx.push(args[0]);
  bool any = false, expanded = true;
  while (expanded) {
    form = macroexpand_1(cx, form, &expanded);
    any = any || expanded;
  }
  cx.mv[0] = form;
  cx.mv[1] = t_or_nil(cx, any);
  cx.mv_count = 2;
  return form;
}

Value native_macro_function(Ctx& cx, const Value* args, int) {
  return as_symbol(cx, args[0])->macro;
}

// The definitions go through LispLibraries, which decides between a deferred library and the
// user when both define a name.
Value native_defmacro(Ctx& cx, const Value* args, int) {
  cx.rt.libraries().define_macro(cx, as_symbol(cx, args[0]), args[1]);
  return args[0];
}

Value native_defun(Ctx& cx, const Value* args, int) {
  Symbol* s = as_symbol(cx, args[0]);
  if (s->is_constant()) simple_error(cx, "defun: cannot redefine the constant " + s->name);
  cx.rt.libraries().define_function(cx, s, args[1]);
  return args[0];
}

Value native_proclaim_special(Ctx& cx, const Value* args, int) {
  as_symbol(cx, args[0])->flags |= Symbol::kSpecial;
  return args[0];
}

Value native_defparameter(Ctx& cx, const Value* args, int) {
  Symbol* s = as_symbol(cx, args[0]);
  if (s->is_constant()) simple_error(cx, "cannot redefine the constant " + s->name);
  s->flags |= Symbol::kSpecial;
  cx.rt.libraries().define_variable(cx, s, args[1]);
  return args[0];
}

Value native_defvar_assigns_p(Ctx& cx, const Value* args, int) {
  return t_or_nil(cx, cx.rt.libraries().defvar_assigns(cx, as_symbol(cx, args[0])));
}

Value native_defconstant(Ctx& cx, const Value* args, int) {
  Symbol* s = as_symbol(cx, args[0]);
  if (s->is_constant() && !eql(s->value, args[1]))
    simple_error(cx, "defconstant: " + s->name + " is already a constant with another value");
  s->value = args[1];
  s->flags |= Symbol::kConstant;
  return args[0];
}

Value native_values(Ctx& cx, const Value* args, int nargs) {
  if (nargs > kMaxMultipleValues)
    simple_error(cx, "values: at most " + std::to_string(kMaxMultipleValues) + " values");
  for (int i = 0; i < nargs; ++i) cx.mv[i] = args[i];
  cx.mv_count = nargs;
  return nargs ? args[0] : Value::nil();
}

Value native_values_list(Ctx& cx, const Value* args, int) {
  std::vector<Value> items = list_to_vector(cx, args[0]);
  return native_values(cx, items.data(), static_cast<int>(items.size()));
}

// (throw tag form) is a macro over this, passing the list of form's values.
Value native_throw(Ctx& cx, const Value* args, int) {
  prepare_deep_unwind(cx);
  throw NonLocalExit{false, args[0], args[1]};
}

// signal: unwinds to a handler-case that handles the condition, or returns nil.
Value native_signal(Ctx& cx, const Value* args, int nargs);

Value format_message(Ctx& cx, Value control, const Value* args, int nargs) {
  Value format = cx.rt.intern("format")->value;
  if (!is_function(format)) return control;
  StackMark mark(cx);
  Value* base = cx.sp;
  cx.push(Value::nil());
  cx.push(control);
  for (int i = 0; i < nargs; ++i) cx.push(args[i]);
  return cx.call(format, base, nargs + 2);
}

// Code names condition types by quoted symbols, which the analyser never sees as references to
// a deferred library's definitions: an unknown type loads the pending libraries first.
bool condition_type_known(Ctx& cx, Value type) {
  return cx.rt.condition_type_p(type) || (cx.rt.load_deferred(cx) && cx.rt.condition_type_p(type));
}

// Initargs (:key value ...) into the condition's slot plist; :format-control and
// :format-arguments make its message as for simple-error.
Value make_condition_from(Ctx& cx, Value type, const Value* initargs, int n) {
  if (!condition_type_known(cx, type))
    type_error(cx, type, "a condition type (see define-condition)");
  StackMark mark(cx);
  Value& slots = cx.push(vector_to_list(cx.rt, initargs, static_cast<size_t>(n)));
  // Slots not given take their :initform, from the type or the nearest ancestor declaring one.
  for (Symbol* ancestor : cx.rt.condition_lineage(type.as<Symbol>())) {
    Value initforms;
    for (Value p = ancestor->plist; p.is_cons() && cdr(p).is_cons(); p = cdr(cdr(p)))
      if (symbol_name(car(p)) == "%condition-initforms") initforms = car(cdr(p));
    for (Value p = initforms; p.is_cons(); p = cdr(p)) {
      Value initarg = car(car(p));
      bool given = false;
      for (Value q = slots; q.is_cons() && cdr(q).is_cons(); q = cdr(cdr(q)))
        given = given || car(q) == initarg;
      if (given) continue;
      Value v = cx.call(cdr(car(p)), {});
      slots = cx.rt.cons(initarg, cx.rt.cons(v, slots));
    }
  }
  std::string message;
  Value control, fargs;
  for (int i = 0; i + 1 < n; i += 2) {
    if (initargs[i] == cx.rt.keyword("format-control")) control = initargs[i + 1];
    if (initargs[i] == cx.rt.keyword("format-arguments")) fargs = initargs[i + 1];
  }
  if (control.is(Type::String)) {
    std::vector<Value> items = list_to_vector(cx, fargs);
    Value text = format_message(cx, control, items.data(), static_cast<int>(items.size()));
    if (text.is(Type::String)) message = text.as<String>()->data;
  } else {
    message = std::string(symbol_name(type));
  }
  return make_condition(cx, type, message, slots);
}

Value native_make_condition(Ctx& cx, const Value* args, int nargs) {
  return make_condition_from(cx, args[0], args + 1, nargs - 1);
}

Value native_error(Ctx& cx, const Value* args, int nargs) {
  Value datum = args[0];
  if (datum.is(Type::Condition)) throw_condition(cx, datum);
  if (datum.is(Type::String)) {
    Value text = format_message(cx, datum, args + 1, nargs - 1);
    std::string message = text.is(Type::String) ? text.as<String>()->data : "error";
    signal_error(cx, cx.rt.sym.simple_error, message);
  }
  if (datum.is(Type::Symbol))
    throw_condition(cx, make_condition_from(cx, datum, args + 1, nargs - 1));
  type_error(cx, datum, "a condition, a condition type or a format string");
}

Value condition_from_designator(Ctx& cx, Symbol* default_type, const Value* args, int nargs) {
  Value datum = args[0];
  if (datum.is(Type::Condition)) return datum;
  if (datum.is(Type::Symbol)) return make_condition_from(cx, datum, args + 1, nargs - 1);
  if (!datum.is(Type::String))
    type_error(cx, datum, "a condition, a condition type or a format string");
  Value text = format_message(cx, datum, args + 1, nargs - 1);
  return make_condition(cx, Value::object(default_type),
                        text.is(Type::String) ? text.as<String>()->data : "");
}

Value native_signal(Ctx& cx, const Value* args, int nargs) {
  Value c = condition_from_designator(cx, cx.rt.sym.simple_condition, args, nargs);
  if (has_handler(cx, c)) throw_condition(cx, c);
  return Value::nil();
}

// warn signals a warning; when nothing handles it, it prints it and returns nil.
Value native_warn(Ctx& cx, const Value* args, int nargs) {
  Value c = condition_from_designator(cx, cx.rt.intern("simple-warning"), args, nargs);
  if (has_handler(cx, c)) throw_condition(cx, c);
  StackMark mark(cx);
  cx.push(c);
  *cx.rt.errors << "WARNING: " << condition_message(cx, c) << "\n";
  return Value::nil();
}

Value native_define_condition_type(Ctx& cx, const Value* args, int) {
  // Code names condition types by quoted symbols, which no library can keep apart from the
  // user's: the deferred libraries load first, so that a type of the user's replaces theirs.
  cx.rt.load_deferred(cx);
  Symbol* name = as_symbol(cx, args[0]);
  std::vector<Symbol*> parents;
  for (Value p = args[1]; p.is_cons(); p = cdr(p)) {
    if (!cx.rt.condition_type_p(car(p))) type_error(cx, car(p), "a condition type");
    parents.push_back(car(p).as<Symbol>());
  }
  if (parents.empty()) parents.push_back(cx.rt.sym.condition);
  cx.rt.define_condition_type(name, std::move(parents));
  return args[0];
}

Value native_condition_slot(Ctx& cx, const Value* args, int nargs) {
  if (!args[0].is(Type::Condition)) type_error(cx, args[0], "a condition");
  for (Value p = args[0].as<Condition>()->slots; p.is_cons() && cdr(p).is_cons(); p = cdr(cdr(p)))
    if (car(p) == args[1]) return car(cdr(p));
  return nargs > 2 ? args[2] : Value::nil();
}

Value native_condition_type(Ctx& cx, const Value* args, int) {
  if (!args[0].is(Type::Condition)) type_error(cx, args[0], "a condition");
  return args[0].as<Condition>()->kind;
}

Value native_condition_backtrace(Ctx& cx, const Value* args, int) {
  if (!args[0].is(Type::Condition)) type_error(cx, args[0], "a condition");
  return args[0].as<Condition>()->backtrace;
}

Value native_conditionp(Ctx& cx, const Value* args, int) {
  return t_or_nil(cx, args[0].is(Type::Condition));
}

Value native_typep_condition(Ctx& cx, const Value* args, int) {
  return t_or_nil(cx, condition_matches(cx, args[0], args[1]));
}

Value native_load(Ctx& cx, const Value* args, int) {
  return load_file(cx, as_string(cx, args[0])->data);
}

// The sandbox tests ask the running program, not a list kept by hand, which natives it refuses.
Value native_file_system_natives(Ctx& cx, const Value*, int) {
  std::vector<std::string_view> names;
  for (const auto& [name, s] : cx.rt.symbol_table())
    if (s->value.is(Type::Native) && s->value.as<Native>()->access == NativeAccess::FileSystem)
      names.push_back(name);
  std::sort(names.begin(), names.end());
  Value out = Value::nil();
  for (auto n = names.rbegin(); n != names.rend(); ++n)
    out = cx.rt.cons(Value::object(cx.rt.intern(*n)), out);
  return out;
}

Value native_yield(Ctx& cx, const Value*, int) {
  Fiber::yield(cx);
  return Value::nil();
}

// Quasiquote expands into these rather than list/append, which a Lisp-1 lets code shadow
// (a macro with a parameter named list is common).
Value native_qq_list(Ctx& cx, const Value* args, int nargs) {
  return vector_to_list(cx.rt, args, static_cast<size_t>(nargs));
}

Value native_qq_append(Ctx& cx, const Value* args, int nargs) {
  if (nargs == 0) return Value::nil();
  StackMark mark(cx);
  Value& result = cx.push(args[nargs - 1]);
  for (int i = nargs - 1; i-- > 0;) {
    std::vector<Value> items = list_to_vector(cx, args[i]);
    for (size_t j = items.size(); j-- > 0;) result = cx.rt.cons(items[j], result);
  }
  return result;
}

Value native_qq_unquote_each(Ctx& cx, const Value* args, int) {
  StackMark mark(cx);
  std::vector<Value> items = list_to_vector(cx, args[0]);
  Value& result = cx.push(Value::nil());
  for (size_t i = items.size(); i-- > 0;)
    result = cx.rt.cons(cx.rt.list({Value::object(cx.rt.sym.unquote), items[i]}), result);
  return result;
}

Value native_gc(Ctx& cx, const Value*, int) {
  cx.rt.collect(cx);
  return Value::fixnum(static_cast<int64_t>(cx.rt.heap().live_bytes()));
}

struct SpecialEntry {
  const char* name;
  SpecialForm form;
};
constexpr SpecialEntry kSpecialForms[] = {
    {"quote", kQuote},
    {"if", kIf},
    {"progn", kProgn},
    {"let", kLet},
    {"let*", kLetStar},
    {"lambda", kLambda},
    {"%named-lambda", kNamedLambda},
    {"%macro-lambda", kMacroLambda},
    {"function", kFunction},
    {"setq", kSetq},
    {"block", kBlock},
    {"return-from", kReturnFrom},
    {"catch", kCatch},
    {"unwind-protect", kUnwindProtect},
    {"handler-case", kHandlerCase},
    {"multiple-value-bind", kMultipleValueBind},
    {"multiple-value-list", kMultipleValueList},
    {"destructuring-bind", kDestructuringBind},
    {"%while", kWhile},
    {"the", kThe},
    {"locally", kLocally},
    {"eval-when", kEvalWhen},
    {"defmacro", kDefmacro},
    {"quasiquote", kQuasiquote},
    {"declare", kDeclare},
};

}  // namespace

NativeFn funcall_native() { return native_funcall; }

void install_evaluator(Runtime& rt) {
  for (const SpecialEntry& e : kSpecialForms) rt.intern(e.name)->special_form = e.form;
  rt.define_native("funcall", native_funcall, Arity::at_least(1),
                   "(funcall f args...) calls f with args.");
  rt.define_native("apply", native_apply, Arity::at_least(2),
                   "(apply f args... list) calls f with args and the elements of list.");
  rt.define_native("eval", native_eval, 1, "(eval form) evaluates form.");
  rt.define_native("macroexpand-1", native_macroexpand_1, 1,
                   "(macroexpand-1 form) expands form once; second value: whether it did.");
  rt.define_native("macroexpand", native_macroexpand, 1,
                   "(macroexpand form) expands form until it is no macro call.");
  rt.define_native("macro-function", native_macro_function, 1,
                   "(macro-function sym) is sym's macro expander, or nil.");
  rt.define_native("%defmacro", native_defmacro, 2, "Installs a macro expander.");
  rt.define_native("%defun", native_defun, 2, "Sets a global function.");
  rt.define_native("%proclaim-special", native_proclaim_special, 1,
                   "Makes a symbol a special variable.");
  rt.define_native("%defparameter", native_defparameter, 2,
                   "Makes a symbol special and sets its global value.");
  rt.define_native("%defvar-assigns-p", native_defvar_assigns_p, 1,
                   "Whether defvar should set the symbol's value (see LispLibraries).");
  rt.define_native("%defconstant", native_defconstant, 2, "Defines a constant.");
  rt.define_native("values", native_values, Arity::at_least(0),
                   "(values a b ...) returns several values.");
  rt.define_native("values-list", native_values_list, 1,
                   "(values-list list) returns the elements of list as values.");
  rt.define_native("%throw", native_throw, 2, "Exits to (catch tag ...) with a list of values.");
  rt.define_native(
      "signal", native_signal, Arity::at_least(1),
      "(signal condition-or-type ...) hands a condition to an active handler, if any.");
  rt.define_native("error", native_error, Arity::at_least(1),
                   "(error \"control\" args...) or (error 'type :initarg v ...) signals an error.");
  rt.define_native("warn", native_warn, Arity::at_least(1),
                   "(warn \"control\" args...) prints a warning to *error-output*.");
  rt.define_native("make-condition", native_make_condition, Arity::at_least(1),
                   "(make-condition 'type :initarg value ...) makes a condition object.");
  rt.define_native("%define-condition-type", native_define_condition_type, 2,
                   "Declares a condition type and its parents.");
  rt.define_native("condition-slot", native_condition_slot, Arity(2, 3),
                   "(condition-slot c :initarg [default]) reads a condition's slot.");
  rt.define_native("condition-type", native_condition_type, 1,
                   "(condition-type c) is the type symbol of condition c.");
  rt.define_native("condition-backtrace", native_condition_backtrace, 1,
                   "(condition-backtrace c) lists the Lisp frames where c was signalled.");
  rt.define_native("conditionp", native_conditionp, 1, "(conditionp x) is true for conditions.");
  rt.define_native("%condition-typep", native_typep_condition, 2,
                   "Whether a condition is of a type (or an (or ...) of types).");
  rt.define_native("load", native_load, 1, "(load \"file.rpl\") evaluates a file.",
                   NativeAccess::FileSystem);
  rt.define_native("%file-system-natives", native_file_system_natives, 0,
                   "The names of the natives that declare file-system access (and so are "
                   "refused under the sandbox), sorted.");
  rt.define_native("yield", native_yield, 0,
                   "(yield) suspends the current task fiber; the scheduler resumes it later.");
  rt.define_native("%qq-list", native_qq_list, Arity::at_least(0), "Quasiquote's list.");
  rt.define_native("%qq-append", native_qq_append, Arity::at_least(0), "Quasiquote's append.");
  rt.define_native("%qq-unquote-each", native_qq_unquote_each, 1, "Quasiquote's ,,@.");
  rt.define_native("gc", native_gc, 0, "(gc) collects garbage now; returns the live heap bytes.");
}

}  // namespace arplan
