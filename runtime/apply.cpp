// The calling convention: frames on the value stack, arity checks, lambda-list binding, the
// depth and C-stack limits, and safe points (where the collector, the step budget and Ctrl-C
// get their turn).
#include <new>
#include <stdexcept>

#include "runtime/analyzer.hpp"
#include "runtime/node_types.hpp"
#include "runtime/printer.hpp"

namespace arplan {

namespace {

constexpr size_t kFrameSlack = 512;  // value-stack room a function body may use for temporaries

[[noreturn]] void arity_error(Ctx& cx, Value f, int nargs, const std::string& expected,
                              const SourcePos* site) {
  signal_error_at(cx, site ? *site : SourcePos{}, cx.rt.sym.program_error,
                  "wrong number of arguments to " + function_name(cx, f) + ": expected " +
                      expected + ", got " + std::to_string(nargs));
}

std::string arity_text(int min, int max) {
  if (max < 0) return "at least " + std::to_string(min);
  if (min == max) return std::to_string(min);
  return std::to_string(min) + " to " + std::to_string(max);
}

[[noreturn]] void too_deep(Ctx& cx, const SourcePos* site) {
  signal_error_at(cx, site ? *site : SourcePos{}, cx.rt.sym.stack_exhausted,
                  "stack exhausted: recursion deeper than " +
                      std::to_string(cx.rt.limits.max_depth) + " calls");
}

Value call_native(Ctx& cx, Value f, Value* base, int nargs, const SourcePos* site) {
  auto* n = f.as<Native>();
  // The sandbox's only gate: refused before the arguments are even looked at, so a sandboxed
  // program learns nothing about the file it named.
  if (n->access == NativeAccess::FileSystem && cx.rt.sandboxed)
    refuse_file_access(cx, function_name(cx, f), site);
  if (nargs < n->min_args || (n->max_args >= 0 && nargs > n->max_args))
    arity_error(cx, f, nargs, arity_text(n->min_args, n->max_args), site);
  cx.frames.push_back({f, site});
  cx.calling = n;
  cx.mv_count = 1;
  Value r;
  try {
    r = n->fn(cx, base + 1, nargs);
  } catch (const std::bad_alloc&) {
    signal_error(cx, cx.rt.sym.heap_exhausted, "out of memory");
  } catch (const std::length_error&) {
    signal_error(cx, cx.rt.sym.heap_exhausted, "out of memory: object too large");
  }
  cx.frames.pop_back();
  return r;
}

}  // namespace

void safe_point_slow(Ctx& cx) {
  Runtime& rt = cx.rt;
  if (rt.steps_taken >= rt.next_poll) charge_step_slow(cx);
  if (rt.heap().wants_collection()) rt.collect(cx);
}

void charge_step_slow(Ctx& cx) {
  Runtime& rt = cx.rt;
  rt.next_poll = rt.steps_taken + 1024;
  if (rt.interrupt_requested.exchange(false, std::memory_order_relaxed))
    signal_error(cx, rt.sym.interrupted, "interrupted");
  if (rt.limits.step_budget && rt.steps_taken > rt.limits.step_budget)
    signal_error(
        cx, rt.sym.step_budget_exhausted,
        "step budget exhausted: more than " + std::to_string(rt.limits.step_budget) + " steps");
  if (rt.limits.step_budget && rt.next_poll > rt.limits.step_budget + 1)
    rt.next_poll = rt.limits.step_budget + 1;
}

Value apply_function(Ctx& cx, Value* base, int nargs, const SourcePos* site) {
  Value f = base[0];
  if (!f.is(Type::Closure)) {
    if (f.is(Type::Native)) return call_native(cx, f, base, nargs, site);
    if (f.is(Type::Symbol)) {  // a function designator, as (funcall 'car x) passes
      Symbol* s = f.as<Symbol>();
      base[0] = cx.symbol_value(s);
      if (!is_function(base[0]) && cx.rt.load_deferred(cx)) base[0] = cx.symbol_value(s);
      if (!is_function(base[0])) undefined_function(cx, s, site ? *site : SourcePos{});
      return apply_function(cx, base, nargs, site);
    }
    signal_error_at(cx, site ? *site : SourcePos{}, cx.rt.sym.type_error,
                    "not a function: " + print_to_string(cx, f, true));
  }
  CodeBody* b = f.as<Closure>()->code->body;
  if (!b->body) {
    cx.sp = base + 1 + nargs;
    b = materialize(cx, f.as<Closure>()->code);
  }
  if (cx.frames.size() >= cx.rt.limits.max_depth) too_deep(cx, site);
  cx.check_c_stack();
  cx.sp = base + 1 + nargs;
  cx.frames.push_back({f, site});
  safe_point(cx);
  Value* top = base + 1 + b->nslots;
  if (top + nargs + kFrameSlack >= cx.stack_limit) cx.stack_overflow();
  if (b->simple) {
    if (static_cast<uint32_t>(nargs) != b->nrequired)
      arity_error(cx, f, nargs, std::to_string(b->nrequired), site);
    for (Value* p = base + 1 + nargs; p < top; ++p) *p = Value::nil();
    cx.sp = top;
    for (uint32_t slot : b->boxed_required) base[slot] = cx.rt.make_box(base[slot]);
    Value r = b->body->eval(cx, base);
    cx.frames.pop_back();
    return r;
  }
  // Move the arguments above the frame so parameters can be laid out in place; special
  // parameters are bound dynamically and unbound on return.
  size_t dynamic_depth = cx.dynamic.size();
  Value* args = top;
  for (int i = nargs; i-- > 0;) args[i] = base[1 + i];
  for (Value* p = base + 1; p < top; ++p) *p = Value::nil();
  cx.sp = args + nargs;
  bind_lambda_list(cx, base, b->params, args, nargs, Value::nil(), b->pos);
  cx.sp = top;
  Value r = b->body->eval(cx, base);
  if (cx.dynamic.size() != dynamic_depth) cx.dynamic.resize(dynamic_depth);
  cx.frames.pop_back();
  return r;
}

Value Ctx::call(Value fn, const Value* args, int nargs) {
  Value* base = sp;
  if (base + nargs + 1 >= stack_limit) stack_overflow();
  *sp++ = fn;
  for (int i = 0; i < nargs; ++i) *sp++ = args[i];
  Value r = apply_function(*this, base, nargs, frames.empty() ? nullptr : frames.back().call_site);
  sp = base;
  return r;
}

void bind_target(Ctx& cx, Value* fp, const BindTarget& t, Value v) {
  if (t.special) {
    cx.dynamic.push_back({t.special, v});
  } else if (t.boxed) {
    fp[t.slot] = cx.rt.make_box(v);
  } else {
    fp[t.slot] = v;
  }
}

namespace {

void bind_param(Ctx& cx, Value* fp, const Param& p, Value v, const SourcePos& pos) {
  if (!p.sub) {
    bind_target(cx, fp, p.target, v);
    return;
  }
  StackMark mark(cx);
  cx.push(v);
  Value* items = cx.sp;
  size_t n = 0;
  Value tail = v;
  for (; tail.is_cons(); tail = tail.as<Cons>()->cdr, ++n) cx.push(tail.as<Cons>()->car);
  if (!tail.is_nil())
    signal_error_at(cx, pos, cx.rt.sym.program_error,
                    "cannot destructure " + print_to_string(cx, v, true) + ": not a proper list");
  bind_lambda_list(cx, fp, *p.sub, items, static_cast<int>(n), v, pos);
}

Value eval_default(Ctx& cx, Value* fp, const Param& p) {
  return p.init ? p.init->eval(cx, fp) : Value::nil();
}

[[noreturn]] void pattern_error(Ctx& cx, const SourcePos& pos, const std::string& what) {
  signal_error_at(cx, pos, cx.rt.sym.program_error, what);
}

}  // namespace

void bind_lambda_list(Ctx& cx, Value* fp, const LambdaList& ll, const Value* args, int nargs,
                      Value whole, const SourcePos& pos) {
  int i = 0;
  if (ll.has_whole) bind_param(cx, fp, ll.whole, whole, pos);
  int nreq = static_cast<int>(ll.required.size());
  int nopt = static_cast<int>(ll.optional.size());
  if (nargs < nreq || (!ll.has_rest && !ll.has_keys && nargs > nreq + nopt)) {
    std::string expected = ll.has_rest || ll.has_keys ? "at least " + std::to_string(nreq)
                           : nopt ? std::to_string(nreq) + " to " + std::to_string(nreq + nopt)
                                  : std::to_string(nreq);
    std::string who = fp[0].is(Type::Closure) && !fp[0].as<Closure>()->code->name.is_nil()
                          ? print_to_string(cx, fp[0].as<Closure>()->code->name, false)
                          : std::string("(lambda)");
    pattern_error(cx, pos,
                  "wrong number of arguments to " + who + ": expected " + expected + ", got " +
                      std::to_string(nargs));
  }
  for (const Param& p : ll.required) bind_param(cx, fp, p, args[i++], pos);
  for (const Param& p : ll.optional) {
    bool given = i < nargs;
    bind_param(cx, fp, p, given ? args[i++] : eval_default(cx, fp, p), pos);
    if (p.has_supplied)
      bind_target(cx, fp, p.supplied, given ? Value::object(cx.rt.sym.t) : Value::nil());
  }
  if (ll.has_rest) {
    Value rest = vector_to_list(cx.rt, args + i, static_cast<size_t>(nargs - i));
    bind_param(cx, fp, ll.rest, rest, pos);
  }
  if (ll.has_keys) {
    if ((nargs - i) % 2 != 0) pattern_error(cx, pos, "odd number of keyword arguments");
    bool allow_other = ll.allow_other_keys;
    for (int k = i; k < nargs; k += 2)
      if (args[k] == cx.rt.keyword("allow-other-keys") && args[k + 1].truthy()) allow_other = true;
    if (!allow_other) {
      for (int k = i; k < nargs; k += 2) {
        bool known = args[k] == cx.rt.keyword("allow-other-keys");
        for (const Param& p : ll.keys) known = known || p.keyword == args[k];
        if (!known)
          pattern_error(cx, pos, "unknown keyword argument " + print_to_string(cx, args[k], true));
      }
    }
    for (const Param& p : ll.keys) {
      int found = -1;
      for (int k = i; k < nargs; k += 2)
        if (args[k] == p.keyword) {
          found = k;
          break;
        }
      bind_param(cx, fp, p, found >= 0 ? args[found + 1] : eval_default(cx, fp, p), pos);
      if (p.has_supplied)
        bind_target(cx, fp, p.supplied, found >= 0 ? Value::object(cx.rt.sym.t) : Value::nil());
    }
  }
  for (const Param& p : ll.aux) bind_param(cx, fp, p, eval_default(cx, fp, p), pos);
}

Value make_closure(Ctx& cx, Value* fp, Code* code) {
  const CodeBody* b = code->body;
  size_t n = b->captures.size();
  size_t bytes = sizeof(Closure) + (n > 1 ? n - 1 : 0) * sizeof(Value);
  auto* c = cx.rt.heap().make_sized<Closure>(bytes, Type::Closure);
  c->code = code;
  c->nupvals = static_cast<uint32_t>(n);
  for (size_t i = 0; i < n; ++i) {
    const Capture& cap = b->captures[i];
    c->upvals[i] = cap.from_parent_slot ? fp[cap.index] : fp[0].as<Closure>()->upvals[cap.index];
  }
  return Value::object(c);
}

void unbound_variable(Ctx& cx, Symbol* s, const SourcePos& pos) {
  signal_error_at(cx, pos, cx.rt.sym.unbound_variable, "unbound variable: " + s->name);
}

void undefined_function(Ctx& cx, Symbol* s, const SourcePos& pos) {
  Value v = cx.symbol_value(s);
  if (v.is_unbound())
    signal_error_at(cx, pos, cx.rt.sym.undefined_function, "undefined function: " + s->name);
  signal_error_at(cx, pos, cx.rt.sym.type_error,
                  "not a function: " + s->name + " is " + print_to_string(cx, v, true));
}

}  // namespace arplan
