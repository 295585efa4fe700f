// The embedding API over Runtime: evaluation on the large main stack, host natives through
// std::function, and Lisp conditions turned into arplan::Error at the boundary.
#include "embedding/interpreter.hpp"

#include <algorithm>
#include <iostream>

#include "runtime/errors.hpp"
#include "runtime/eval.hpp"
#include "runtime/fiber.hpp"
#include "runtime/printer.hpp"
#include "runtime/reader.hpp"
#include "stdlib/prelude.hpp"
#include "stdlib/stdlib.hpp"

namespace arplan {

namespace {

Error to_error(Ctx& cx, Value condition) {
  std::string type = condition.is(Type::Condition)
                         ? std::string(symbol_name(condition.as<Condition>()->kind))
                         : "error";
  std::string message = condition_message(cx, condition);
  std::vector<std::string> frames;
  if (condition.is(Type::Condition))
    for (Value p = condition.as<Condition>()->backtrace; p.is_cons(); p = cdr(p))
      frames.push_back(car(p).as<String>()->data);
  return Error(format_error_report(cx, condition), type, message, frames);
}

}  // namespace

// Runs `body` on the main stack, or on the context of the host function calling back into the
// API; a Lisp condition or a stray non-local exit comes back as arplan::Error, and the context
// is left as it was found.
template <class Body>
Value Interpreter::guarded(Body&& body) {
  Runtime& rt = *rt_;
  Value result;
  std::exception_ptr failure;
  Ctx* caller = host_caller_;
  auto attempt = [&] {
    Ctx& cx = caller ? *caller : rt.main();
    ContextState state(cx);
    try {
      try {
        result = body(cx);
      } catch (NonLocalExit& e) {
        state.restore(cx);
        signal_error(cx, rt.sym.control_error,
                     e.is_block ? "return-from: the block has already been exited"
                                : "throw: no catch for tag " + print_to_string(cx, e.tag, true));
      }
    } catch (LispThrow& e) {
      state.restore(cx);
      try {
        failure = std::make_exception_ptr(to_error(cx, e.condition.get()));
      } catch (LispThrow&) {
        failure = std::make_exception_ptr(Error("error: (while reporting an error)", "error",
                                                "error while reporting an error", {}));
      }
    } catch (const std::bad_alloc&) {
      state.restore(cx);
      failure = std::make_exception_ptr(
          Error("error: heap exhausted (out of memory)", "heap-exhausted", "heap exhausted", {}));
    } catch (...) {
      state.restore(cx);
      failure = std::current_exception();
    }
  };
  if (caller)
    attempt();
  else
    run_on_main_stack(rt, attempt);
  if (failure) std::rethrow_exception(failure);
  return result;
}

Value Interpreter::call_host_function(Ctx& cx, const Value* args, int nargs) {
  auto* fn = static_cast<HostFunction*>(cx.calling->data);
  Args handles;
  handles.reserve(static_cast<size_t>(nargs));
  for (int i = 0; i < nargs; ++i) handles.emplace_back(cx.rt, args[i]);
  Interpreter* owner = static_cast<Interpreter*>(cx.rt.host);
  Ctx* outer = owner->host_caller_;
  owner->host_caller_ = &cx;
  std::string message;
  try {
    Value v = (*fn)(*owner, handles).get();
    owner->host_caller_ = outer;
    return v;
  } catch (const Error& e) {
    message = e.message();
  } catch (...) {
    owner->host_caller_ = outer;
    throw;
  }
  owner->host_caller_ = outer;
  simple_error(cx, message);
}

Interpreter::Interpreter() : Interpreter(Options{}) {}

Interpreter::Interpreter(Options options) : rt_(std::make_unique<Runtime>(options.limits)) {
  rt_->sandboxed = options.sandboxed;
  if (options.output) rt_->output = options.output;
  if (options.errors) rt_->errors = options.errors;
  rt_->host = this;
  guarded([&](Ctx& cx) {
    install_stdlib(*rt_);
    load_prelude(cx);
    return Value::nil();
  });
}

Interpreter::~Interpreter() = default;

// Each evaluation a host starts gets the whole step budget and a clear interrupt flag.
void Interpreter::begin_evaluation() {
  rt_->steps_taken = 0;
  rt_->next_poll = 1024;
  rt_->interrupt_requested.store(false);
}

Handle Interpreter::eval(std::string_view code, std::string_view source_name) {
  begin_evaluation();
  return Handle(*rt_, guarded([&](Ctx& cx) { return eval_source(cx, code, source_name); }));
}

Handle Interpreter::load_file(const std::string& path) {
  begin_evaluation();
  return Handle(*rt_, guarded([&](Ctx& cx) { return arplan::load_file(cx, path); }));
}

void Interpreter::define_native(std::string_view name, HostFunction fn, Arity arity,
                                std::string doc, NativeAccess access) {
  host_functions_.push_back(std::make_unique<HostFunction>(std::move(fn)));
  docs_.push_back(std::make_unique<std::string>(std::move(doc)));
  Value native = rt_->define_native(name, call_host_function, arity, docs_.back()->c_str(), access);
  native.as<Native>()->data = host_functions_.back().get();
}

Handle Interpreter::call(std::string_view function_name, const Args& args) {
  return call(Handle(*rt_, Value::object(rt_->intern(function_name))), args);
}

Handle Interpreter::call(const Handle& function, const Args& args) {
  return Handle(*rt_, guarded([&](Ctx& cx) {
    Value f = function.get();
    if (f.is(Type::Symbol)) f = cx.symbol_value(f.as<Symbol>());
    if (!is_function(f)) type_error(cx, function.get(), "a function or a symbol naming one");
    StackMark mark(cx);
    Value* base = cx.sp;
    for (const Handle& h : args) cx.push(h.get());
    return cx.call(f, base, static_cast<int>(args.size()));
  }));
}

Handle Interpreter::integer(int64_t n) {
  if (!fits_fixnum(n))
    throw Error("error: integer out of range", "arithmetic-error", "integer out of range", {});
  return Handle(*rt_, Value::fixnum(n));
}
Handle Interpreter::real(double d) { return Handle(*rt_, rt_->make_float(d)); }
Handle Interpreter::string(std::string_view s) { return Handle(*rt_, rt_->make_string(s)); }
Handle Interpreter::symbol(std::string_view name) {
  if (name == "nil") return nil();
  return Handle(*rt_, Value::object(rt_->intern(name)));
}
Handle Interpreter::nil() { return Handle(*rt_, Value::nil()); }

namespace {
[[noreturn]] void conversion_error(const std::string& expected, const std::string& got) {
  std::string message = "type error: expected " + expected + ", got " + got;
  throw Error("error: " + message, "type-error", message, {});
}
}  // namespace

int64_t Interpreter::to_integer(const Handle& h) {
  if (!h.get().is_fixnum()) conversion_error("an integer", print(h));
  return h.get().as_fixnum();
}

double Interpreter::to_real(const Handle& h) {
  Value v = h.get();
  if (v.is_fixnum()) return static_cast<double>(v.as_fixnum());
  if (v.is(Type::Float)) return v.as<Float>()->value;
  conversion_error("a number", print(h));
}

std::string Interpreter::to_string(const Handle& h) {
  if (!h.get().is(Type::String)) conversion_error("a string", print(h));
  return h.get().as<String>()->data;
}

std::string Interpreter::print(const Handle& h, bool escape) {
  std::string out;
  guarded([&](Ctx& cx) {
    out = print_to_string(cx, h.get(), escape);
    return Value::nil();
  });
  return out;
}

std::vector<std::string> Interpreter::complete(std::string_view prefix) const {
  std::vector<std::string> out;
  for (auto& [name, sym] : rt_->symbol_table()) {
    if (name.empty()) continue;
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    if (name[0] == '%' && (prefix.empty() || prefix[0] != '%')) continue;  // internals
    bool useful = !sym->value.is_unbound() || is_function(sym->macro) || sym->special_form ||
                  sym->is_keyword();
    if (useful) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool Interpreter::incomplete(std::string_view code) {
  bool open = false;
  guarded([&](Ctx& cx) {
    try {
      Reader reader(cx, code, "<input>");
      while (reader.read()) {
      }
    } catch (LispThrow& e) {
      Value c = e.condition.get();
      open = c.is(Type::Condition) &&
             cx.rt.subtype_of(c.as<Condition>()->kind, Value::object(cx.rt.sym.end_of_file));
    }
    return Value::nil();
  });
  return open;
}

}  // namespace arplan
