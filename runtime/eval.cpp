// Node evaluation for the control forms (let, loops, blocks, unwinding, handlers, multiple
// values) and the evaluator's entry points. Non-local exits are C++ exceptions; every catch
// site restores the context's stacks with ContextState before running Lisp code again.
#include "runtime/eval.hpp"

#include <exception>
#include <fstream>
#include <sstream>

#include "runtime/analyzer.hpp"
#include "runtime/libraries.hpp"
#include "runtime/node_types.hpp"
#include "runtime/printer.hpp"
#include "runtime/reader.hpp"

namespace arplan {

Value LetNode::eval(Ctx& cx, Value* fp) const {
  size_t dynamic_depth = cx.dynamic.size();
  if (!binds_specials || sequential) {
    for (auto& [target, init] : bindings) bind_target(cx, fp, target, init->eval(cx, fp));
  } else {
    // Parallel binding of specials: evaluate every init before any binding takes effect.
    Value* saved = cx.sp;
    for (auto& [target, init] : bindings) cx.push(init->eval(cx, fp));
    for (size_t i = 0; i < bindings.size(); ++i) bind_target(cx, fp, bindings[i].first, saved[i]);
    cx.sp = saved;
  }
  cx.mv_count = 1;
  Value r = body->eval(cx, fp);
  if (binds_specials) cx.dynamic.resize(dynamic_depth);
  return r;
}

Value PrimitiveCallNode::eval(Ctx& cx, Value* fp) const {
  Value x = a->eval(cx, fp);
  Value y;
  if (b) {
    if (b->may_call) {
      cx.push(x);
      y = b->eval(cx, fp);
      x = cx.pop();
    } else {
      y = b->eval(cx, fp);
    }
  }
  cx.mv_count = 1;
  if (symbol->value == original) {
    if (x.is_fixnum() && (!b || y.is_fixnum())) {
      int64_t i = x.as_fixnum(), j = b ? y.as_fixnum() : 0, r;
      switch (op) {
        case kAdd:
          if (!__builtin_add_overflow(i, j, &r) && fits_fixnum(r)) return Value::fixnum(r);
          break;
        case kSub:
          if (!__builtin_sub_overflow(i, j, &r) && fits_fixnum(r)) return Value::fixnum(r);
          break;
        case kMul:
          if (!__builtin_mul_overflow(i, j, &r) && fits_fixnum(r)) return Value::fixnum(r);
          break;
        case kLt:
          return i < j ? Value::object(cx.rt.sym.t) : Value::nil();
        case kGt:
          return i > j ? Value::object(cx.rt.sym.t) : Value::nil();
        case kLe:
          return i <= j ? Value::object(cx.rt.sym.t) : Value::nil();
        case kGe:
          return i >= j ? Value::object(cx.rt.sym.t) : Value::nil();
        case kNumEq:
          return i == j ? Value::object(cx.rt.sym.t) : Value::nil();
        case kInc:
          if (fits_fixnum(i + 1)) return Value::fixnum(i + 1);
          break;
        case kDec:
          if (fits_fixnum(i - 1)) return Value::fixnum(i - 1);
          break;
        default:
          break;
      }
    }
    switch (op) {
      case kCar:
        if (x.is_cons()) return x.as<Cons>()->car;
        if (x.is_nil()) return x;
        break;
      case kCdr:
        if (x.is_cons()) return x.as<Cons>()->cdr;
        if (x.is_nil()) return x;
        break;
      case kCons:
        return cx.rt.cons(x, y);
      case kEq:
        return x == y ? Value::object(cx.rt.sym.t) : Value::nil();
      case kNot:
        return x.is_nil() ? Value::object(cx.rt.sym.t) : Value::nil();
      default:
        break;
    }
  }
  return slow(cx, x, y);
}

Value PrimitiveCallNode::slow(Ctx& cx, Value x, Value y) const {
  Value f = cx.symbol_value(symbol);
  if (!is_function(f)) undefined_function(cx, symbol, pos);
  Value* base = cx.sp;
  cx.push(f);
  cx.push(x);
  if (b) cx.push(y);
  Value r = apply_function(cx, base, b ? 2 : 1, &pos);
  cx.sp = base;
  return r;
}

Value WhileNode::eval(Ctx& cx, Value* fp) const {
  for (;;) {
    safe_point(cx);
    if (!test->eval(cx, fp).truthy()) break;
    body->eval(cx, fp);
  }
  cx.mv_count = 1;
  return Value::nil();
}

Value BlockNode::eval(Ctx& cx, Value* fp) const {
  Value token = Value::fixnum(cx.rt.next_block_token++);
  bind_target(cx, fp, this->token, token);
  ContextState state(cx);
  try {
    return body->eval(cx, fp);
  } catch (NonLocalExit& e) {
    if (!e.is_block || !(e.tag == token)) throw;
    state.restore(cx);
    return e.value;
  }
}

Value ReturnFromNode::eval(Ctx& cx, Value* fp) const {
  Value token = this->token.load(fp);
  Value v = value->eval(cx, fp);
  prepare_deep_unwind(cx);
  throw NonLocalExit{true, token, v};
}

Value CatchNode::eval(Ctx& cx, Value* fp) const {
  Value t = tag->eval(cx, fp);
  cx.push(t);
  ContextState state(cx);
  try {
    Value r = body->eval(cx, fp);
    cx.pop();
    return r;
  } catch (NonLocalExit& e) {
    if (e.is_block || !eql(e.tag, t)) throw;
    state.restore(cx);
    cx.pop();
    // throw sends the list of its form's values.
    int n = 0;
    for (Value p = e.value; p.is_cons() && n < kMaxMultipleValues; p = cdr(p)) cx.mv[n++] = car(p);
    cx.mv_count = n;
    return n ? cx.mv[0] : Value::nil();
  }
}

namespace {
// Runs a cleanup form with the multiple-value register saved, so cleanups cannot change the
// values the protected form returns.
void run_cleanup(Ctx& cx, Value* fp, Node* cleanup) {
  int count = cx.mv_count;
  Value saved[kMaxMultipleValues];
  for (int i = 0; i < count && i < kMaxMultipleValues; ++i) saved[i] = cx.mv[i];
  Value* mark = cx.sp;
  for (int i = 0; i < count && i < kMaxMultipleValues; ++i) cx.push(saved[i]);
  cleanup->eval(cx, fp);
  cx.sp = mark;
  cx.mv_count = count;
  for (int i = 0; i < count && i < kMaxMultipleValues; ++i) cx.mv[i] = saved[i];
}
}  // namespace

// The cleanup runs after the catch block is left, with the exception held in an exception_ptr:
// a cleanup may wait (a task evaporating runs cleanups that switch fibers), and switching
// fibers inside a catch block would interleave the thread's record of caught exceptions.
Value UnwindProtectNode::eval(Ctx& cx, Value* fp) const {
  ContextState state(cx);
  Value r;
  std::exception_ptr pending;
  NonLocalExit* exit = nullptr;  // lives in `pending`
  try {
    r = body->eval(cx, fp);
  } catch (NonLocalExit& e) {
    exit = &e;
    pending = std::current_exception();
  } catch (...) {
    pending = std::current_exception();
  }
  if (!pending) {
    cx.push(r);
    run_cleanup(cx, fp, cleanup);
    return cx.pop();
  }
  state.restore(cx);
  if (exit) {  // the exit's values stay rooted on the stack while the cleanup runs
    cx.push(exit->tag);
    cx.push(exit->value);
  }
  run_cleanup(cx, fp, cleanup);
  if (exit) {
    exit->value = cx.pop();
    exit->tag = cx.pop();
  }
  std::rethrow_exception(pending);
}

bool has_handler(Ctx& cx, Value condition) {
  for (const std::vector<Value>* specs : cx.handlers)
    for (Value spec : *specs)
      if (condition_matches(cx, condition, spec)) return true;
  return false;
}

bool condition_matches(Ctx& cx, Value condition, Value spec) {
  if (spec.is_cons() && symbol_name(car(spec)) == "or") {
    for (Value p = cdr(spec); p.is_cons(); p = cdr(p))
      if (condition_matches(cx, condition, car(p))) return true;
    return false;
  }
  Value type = condition.is(Type::Condition) ? condition.as<Condition>()->kind : Value::nil();
  return cx.rt.subtype_of(type, spec);
}

Value HandlerCaseNode::eval(Ctx& cx, Value* fp) const {
  ContextState state(cx);
  const HandlerClause* chosen = nullptr;
  Value condition;
  try {
    cx.handlers.push_back(&type_specs);
    Value r = body->eval(cx, fp);
    cx.handlers.pop_back();
    return r;
  } catch (LispThrow& e) {
    condition = e.condition.get();
    for (const HandlerClause& c : clauses)
      if (condition_matches(cx, condition, c.type_spec)) {
        chosen = &c;
        break;
      }
    if (!chosen) throw;
  }
  state.restore(cx);
  cx.mv_count = 1;
  if (chosen->has_var) bind_target(cx, fp, chosen->var, condition);
  return chosen->body->eval(cx, fp);
}

namespace {
// The values of the form just evaluated, given its primary value.
int collect_values(Ctx& cx, Value primary, Value* out) {
  if (cx.mv_count > 1 && cx.mv[0] == primary) {
    for (int i = 0; i < cx.mv_count; ++i) out[i] = cx.mv[i];
    return cx.mv_count;
  }
  if (cx.mv_count == 0 && primary.is_nil()) return 0;
  out[0] = primary;
  return 1;
}
}  // namespace

Value MultipleValueBindNode::eval(Ctx& cx, Value* fp) const {
  cx.mv_count = 1;
  Value primary = form->eval(cx, fp);
  Value values[kMaxMultipleValues];
  int n = collect_values(cx, primary, values);
  cx.mv_count = 1;
  Value* mark = cx.sp;
  for (int i = 0; i < n; ++i) cx.push(values[i]);
  size_t dynamic_depth = cx.dynamic.size();
  for (size_t i = 0; i < vars.size(); ++i)
    bind_target(cx, fp, vars[i], static_cast<int>(i) < n ? mark[i] : Value::nil());
  cx.sp = mark;
  Value r = body->eval(cx, fp);
  cx.dynamic.resize(dynamic_depth);
  return r;
}

Value MultipleValueListNode::eval(Ctx& cx, Value* fp) const {
  cx.mv_count = 1;
  Value primary = form->eval(cx, fp);
  Value values[kMaxMultipleValues];
  int n = collect_values(cx, primary, values);
  cx.mv_count = 1;
  return vector_to_list(cx.rt, values, static_cast<size_t>(n));
}

Value DestructuringBindNode::eval(Ctx& cx, Value* fp) const {
  Value* mark = cx.sp;
  Value w = whole ? whole->eval(cx, fp) : Value::nil();
  cx.push(w);
  Value v = value->eval(cx, fp);
  cx.push(v);
  Value* items = cx.sp;
  size_t n = 0;
  Value tail = v;
  for (; tail.is_cons(); tail = tail.as<Cons>()->cdr, ++n) cx.push(tail.as<Cons>()->car);
  if (!tail.is_nil()) {
    if (!pattern.has_rest)
      signal_error_at(cx, pos, cx.rt.sym.program_error,
                      "cannot destructure " + print_to_string(cx, v, true) + ": not a proper list");
  }
  size_t dynamic_depth = cx.dynamic.size();
  bind_lambda_list(cx, fp, pattern, items, static_cast<int>(n), whole ? w : v, pos);
  if (!tail.is_nil() && pattern.has_rest) {
    // A dotted tail binds the rest parameter to the improper remainder.
    size_t nfixed = pattern.required.size() + pattern.optional.size();
    Value rest = tail;
    for (size_t i = n; i-- > nfixed;) rest = cx.rt.cons(items[i], rest);
    bind_target(cx, fp, pattern.rest.target, rest);
  }
  cx.sp = mark;
  Value r = body->eval(cx, fp);
  cx.dynamic.resize(dynamic_depth);
  return r;
}

// --- entry points

Value eval_form(Ctx& cx, Value form) {
  Value* fp = cx.sp;
  cx.push(form);
  Analyzer analyzer(cx);
  Code* code = analyzer.analyze_toplevel(form);
  fp[0] = Value::object(code);
  CodeBody* b = code->body;
  if (fp + 1 + b->nslots + 512 >= cx.stack_limit) cx.stack_overflow();
  for (uint32_t i = 1; i <= b->nslots; ++i) fp[i] = Value::nil();
  cx.sp = fp + 1 + b->nslots;
  cx.mv_count = 1;
  Value r = b->body->eval(cx, fp);
  cx.sp = fp;
  return r;
}

namespace {

Value eval_all(Ctx& cx, Reader& reader) {
  Value result;
  Value* mark = cx.sp;
  cx.push(result);
  while (auto form = reader.read()) {
    Value r = eval_form(cx, *form);
    // Keep every value the last form returned for the caller.
    Value saved[kMaxMultipleValues];
    int n = cx.mv_count;
    for (int i = 0; i < n && i < kMaxMultipleValues; ++i) saved[i] = cx.mv[i];
    *mark = r;
    cx.mv_count = n;
    for (int i = 0; i < n && i < kMaxMultipleValues; ++i) cx.mv[i] = saved[i];
  }
  result = *mark;
  cx.sp = mark;
  return result;
}

}  // namespace

Value eval_source(Ctx& cx, std::string_view text, std::string_view file) {
  Reader reader(cx, text, file);
  return eval_all(cx, reader);
}

Value eval_library_source(Ctx& cx, std::string_view text, std::string_view file) {
  Reader reader(cx, text, cx.rt.libraries().library_file(file));
  return eval_all(cx, reader);
}

Value load_file(Ctx& cx, const std::string& path) {
  if (cx.rt.sandboxed) refuse_file_access(cx, "load");  // a host's load_file on a sandbox
  std::ifstream in(path, std::ios::binary);
  if (!in) signal_error(cx, cx.rt.sym.file_error, "load: cannot open " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  eval_source(cx, buffer.str(), path);
  return Value::object(cx.rt.sym.t);
}

}  // namespace arplan
