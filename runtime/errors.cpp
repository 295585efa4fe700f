// Making, signalling and reporting conditions. A report reads
//   plan.rpl:3:5: error: unbound variable: cup
//     at pick (plan.rpl:9:3)
// with one line per Lisp frame, innermost first. The position is the user's: an error raised
// inside a library's Lisp (the prelude, the plan layer) names the innermost call from the
// user's code, and the backtrace still shows the library's frames.
#include "runtime/errors.hpp"

#include "runtime/libraries.hpp"
#include "runtime/printer.hpp"

#if defined(ARPLAN_ASAN)
#include <sanitizer/asan_interface.h>
#endif

namespace arplan {

std::string function_name(Ctx& cx, Value fn) {
  if (fn.is(Type::Closure)) {
    Value name = fn.as<Closure>()->code->name;
    return name.is_nil() ? "(lambda)" : print_to_string(cx, name, false);
  }
  if (fn.is(Type::Native)) return print_to_string(cx, fn.as<Native>()->name, false);
  return print_to_string(cx, fn, true);
}

// Consecutive identical frames (a deep recursion) collapse into one line with a count.
Value capture_backtrace(Ctx& cx) {
  constexpr size_t kMaxLines = 30;
  Runtime& rt = cx.rt;
  size_t n = cx.frames.size();
  std::vector<std::string> lines;
  size_t i = 0;
  while (i < n && lines.size() < kMaxLines) {
    const Frame& f = cx.frames[n - 1 - i];
    size_t repeat = 1;
    while (i + repeat < n && cx.frames[n - 1 - i - repeat].fn == f.fn &&
           cx.frames[n - 1 - i - repeat].call_site == f.call_site)
      ++repeat;
    std::string line = function_name(cx, f.fn);
    if (f.call_site && f.call_site->known()) line += " (" + to_string(*f.call_site) + ")";
    if (repeat > 1) line += " [" + std::to_string(repeat) + " times]";
    lines.push_back(std::move(line));
    i += repeat;
  }
  if (i < n) lines.push_back("... " + std::to_string(n - i) + " more frames");
  Value result;
  for (size_t k = lines.size(); k-- > 0;) result = rt.cons(rt.make_string(lines[k]), result);
  return result;
}

Value make_condition(Ctx& cx, Value type, std::string message, Value slots) {
  Runtime& rt = cx.rt;
  auto* c = rt.heap().make<Condition>(Type::Condition);
  c->kind = type;
  c->message = Value::nil();
  c->slots = slots;
  c->backtrace = Value::nil();
  Value cv = Value::object(c);
  StackMark mark(cx);
  cx.push(cv);
  c->message = rt.make_string(message);
  c->backtrace = capture_backtrace(cx);
  for (size_t i = cx.frames.size(); i-- > 0;)
    if (cx.frames[i].call_site && cx.frames[i].call_site->known()) {
      c->pos = *cx.frames[i].call_site;
      break;
    }
  c->pos = cx.rt.libraries().user_position(cx, c->pos);
  return cv;
}

void prepare_deep_unwind_slow(Ctx& cx) {
#if defined(ARPLAN_ASAN)
  char probe;
  auto sp = reinterpret_cast<uintptr_t>(&probe);
  if (cx.c_stack_top > sp && cx.c_stack_top - sp > (size_t{48} << 20))
    __asan_unpoison_memory_region(&probe, cx.c_stack_top - sp);
#else
  (void)cx;
#endif
}

void throw_condition(Ctx& cx, Value condition) {
  Handle rooted(cx.rt, condition);
  prepare_deep_unwind(cx);
  throw LispThrow{std::move(rooted)};
}

void signal_error(Ctx& cx, Symbol* type, std::string message) {
  throw_condition(cx, make_condition(cx, Value::object(type), std::move(message)));
}

void signal_error_at(Ctx& cx, const SourcePos& pos, Symbol* type, std::string message) {
  Value c = make_condition(cx, Value::object(type), std::move(message));
  if (pos.known()) c.as<Condition>()->pos = cx.rt.libraries().user_position(cx, pos);
  throw_condition(cx, c);
}

void simple_error(Ctx& cx, std::string message) {
  signal_error(cx, cx.rt.sym.simple_error, std::move(message));
}

void refuse_file_access(Ctx& cx, std::string_view who, const SourcePos* site) {
  signal_error_at(cx, site ? *site : SourcePos{}, cx.rt.sym.file_error,
                  std::string(who) + ": file access is disabled in the sandbox");
}

void type_error(Ctx& cx, Value datum, std::string_view expected) {
  std::string shown = print_to_string(cx, datum, true);
  if (shown.size() > 200) shown = shown.substr(0, 200) + "...";
  signal_error(cx, cx.rt.sym.type_error,
               "type error: expected " + std::string(expected) + ", got " + shown);
}

std::string condition_message(Ctx& cx, Value condition) {
  if (!condition.is(Type::Condition)) return print_to_string(cx, condition, false);
  auto* c = condition.as<Condition>();
  Value report = Value::nil();
  if (c->kind.is(Type::Symbol)) {
    for (Symbol* type : cx.rt.condition_lineage(c->kind.as<Symbol>())) {
      for (Value p = type->plist; p.is_cons() && cdr(p).is_cons(); p = cdr(cdr(p)))
        if (symbol_name(car(p)) == "%condition-report") report = car(cdr(p));
      if (!report.is_nil()) break;
    }
  }
  if (is_function(report)) {
    Value text = cx.call(report, {condition});
    if (text.is(Type::String)) return text.as<String>()->data;
  }
  return c->message.is(Type::String) ? c->message.as<String>()->data : std::string();
}

std::string format_error_report(Ctx& cx, Value condition) {
  std::string out;
  std::string message = condition_message(cx, condition);
  if (condition.is(Type::Condition)) {
    auto* c = condition.as<Condition>();
    bool positioned_by_reader = cx.rt.subtype_of(c->kind, Value::object(cx.rt.sym.reader_error)) ||
                                cx.rt.subtype_of(c->kind, Value::object(cx.rt.sym.end_of_file));
    if (c->pos.known() && !positioned_by_reader) out += to_string(c->pos) + ": ";
    out += "error: " + message;
    for (Value p = c->backtrace; p.is_cons(); p = cdr(p))
      out += "\n  at " + car(p).as<String>()->data;
  } else {
    out += "error: " + message;
  }
  return out;
}

}  // namespace arplan
