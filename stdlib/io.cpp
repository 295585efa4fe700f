// The printing and reading natives (print, prin1, princ, write-string, read-from-string, ...)
// on top of the reader, the printer and the stream objects; register_text_io wires all text
// I/O, format included.
#include <initializer_list>

#include "runtime/printer.hpp"
#include "runtime/reader.hpp"
#include "stdlib/stdlib.hpp"
#include "stdlib/streams.hpp"

namespace arplan {

namespace {

Value optional_arg(const Value* args, int nargs, int i) {
  return i < nargs ? args[i] : Value::nil();
}

// Keyword arguments args[first..nargs) of the natives below, checked against `allowed`.
class KeyArgs {
 public:
  KeyArgs(Ctx& cx, const char* who, const Value* args, int nargs, int first,
          std::initializer_list<std::string_view> allowed)
      : args_(args), nargs_(nargs), first_(first) {
    if ((nargs - first) % 2 != 0)
      signal_error(cx, cx.rt.sym.program_error,
                   std::string(who) + ": odd number of keyword arguments");
    for (int i = first; i < nargs; i += 2) {
      Value k = args[i];
      bool ok = k.is(Type::Symbol) && k.as<Symbol>()->is_keyword();
      if (ok) {
        ok = false;
        for (std::string_view a : allowed) ok = ok || k.as<Symbol>()->name == a;
      }
      if (!ok)
        signal_error(cx, cx.rt.sym.program_error,
                     std::string(who) + ": unknown keyword argument " + print_to_string(cx, k));
    }
  }
  // The first occurrence wins, as in CL.
  Value get(std::string_view name, Value fallback) const {
    for (int i = first_; i < nargs_; i += 2)
      if (args_[i].as<Symbol>()->name == name) return args_[i + 1];
    return fallback;
  }

 private:
  const Value* args_;
  int nargs_, first_;
};

Value print_with(Ctx& cx, Value object, Value stream, bool escape, const char* before,
                 const char* after) {
  std::string out = before;
  print_value(cx, out, object, escape);
  out += after;
  write_string(cx, stream, out);
  return object;
}

Value print(Ctx& cx, const Value* args, int nargs) {
  return print_with(cx, args[0], optional_arg(args, nargs, 1), true, "\n", " ");
}
Value prin1(Ctx& cx, const Value* args, int nargs) {
  return print_with(cx, args[0], optional_arg(args, nargs, 1), true, "", "");
}
Value princ(Ctx& cx, const Value* args, int nargs) {
  return print_with(cx, args[0], optional_arg(args, nargs, 1), false, "", "");
}
Value pprint(Ctx& cx, const Value* args, int nargs) {
  print_with(cx, args[0], optional_arg(args, nargs, 1), true, "\n", "");
  cx.mv_count = 0;  // CL's pprint returns no values
  return Value::nil();
}

// *print-escape* gives write's default, as in CL; :readably t implies escaping.
bool escape_option(Ctx& cx, const KeyArgs& kw) {
  Value dflt = cx.symbol_value(cx.rt.sym.print_escape);
  return kw.get("escape", dflt).truthy() || kw.get("readably", Value::nil()).truthy();
}

Value write(Ctx& cx, const Value* args, int nargs) {
  KeyArgs kw(cx, "write", args, nargs, 1, {"stream", "escape", "readably", "pretty"});
  bool escape = escape_option(cx, kw);
  return print_with(cx, args[0], kw.get("stream", Value::nil()), escape, "", "");
}

Value write_to_string(Ctx& cx, const Value* args, int nargs) {
  KeyArgs kw(cx, "write-to-string", args, nargs, 1, {"escape", "readably", "pretty"});
  bool escape = escape_option(cx, kw);
  return cx.rt.make_string(print_to_string(cx, args[0], escape));
}

Value prin1_to_string(Ctx& cx, const Value* args, int) {
  return cx.rt.make_string(print_to_string(cx, args[0], true));
}
Value princ_to_string(Ctx& cx, const Value* args, int) {
  return cx.rt.make_string(print_to_string(cx, args[0], false));
}

Value terpri(Ctx& cx, const Value* args, int nargs) {
  write_string(cx, optional_arg(args, nargs, 0), "\n");
  return Value::nil();
}

// (write-string string &optional stream &key start end), and write-line with a newline.
Value write_string_with(Ctx& cx, const Value* args, int nargs, const char* who, bool newline) {
  const std::string& s = as_string(cx, args[0])->data;
  KeyArgs kw(cx, who, args, nargs, nargs > 1 ? 2 : 1, {"start", "end"});
  Value start = kw.get("start", Value::fixnum(0)), end = kw.get("end", Value::nil());
  int64_t b = as_fixnum(cx, start);
  int64_t e = end.is_nil() ? static_cast<int64_t>(s.size()) : as_fixnum(cx, end);
  if (b < 0 || e < b || e > static_cast<int64_t>(s.size()))
    signal_error(cx, cx.rt.sym.error,
                 std::string(who) + ": bounds " + std::to_string(b) + ".." + std::to_string(e) +
                     " do not fit a string of length " + std::to_string(s.size()));
  std::string out = s.substr(static_cast<size_t>(b), static_cast<size_t>(e - b));
  if (newline) out += '\n';
  write_string(cx, optional_arg(args, nargs, 1), out);
  return args[0];
}
Value write_string_native(Ctx& cx, const Value* args, int nargs) {
  return write_string_with(cx, args, nargs, "write-string", false);
}
Value write_line(Ctx& cx, const Value* args, int nargs) {
  return write_string_with(cx, args, nargs, "write-line", true);
}

Value write_char(Ctx& cx, const Value* args, int nargs) {
  if (!args[0].is_char()) type_error(cx, args[0], "a character");
  std::string out;
  put_character(out, args[0].as_char());
  write_string(cx, optional_arg(args, nargs, 1), out);
  return args[0];
}

// (read-from-string string &optional eof-error-p eof-value &key start end
// preserve-whitespace): the form and the index after it.
Value read_from_string_native(Ctx& cx, const Value* args, int nargs) {
  const std::string& text = as_string(cx, args[0])->data;
  bool eof_error = nargs < 2 || args[1].truthy();
  Value eof_value = optional_arg(args, nargs, 2);
  KeyArgs kw(cx, "read-from-string", args, nargs, nargs > 3 ? 3 : nargs,
             {"start", "end", "preserve-whitespace"});
  int64_t start = as_fixnum(cx, kw.get("start", Value::fixnum(0)));
  Value end_arg = kw.get("end", Value::nil());
  int64_t end = end_arg.is_nil() ? static_cast<int64_t>(text.size()) : as_fixnum(cx, end_arg);
  if (start < 0 || end < start || end > static_cast<int64_t>(text.size()))
    signal_error(cx, cx.rt.sym.error,
                 "read-from-string: bounds " + std::to_string(start) + ".." + std::to_string(end) +
                     " do not fit a string of length " + std::to_string(text.size()));
  std::string_view view = std::string_view(text).substr(0, static_cast<size_t>(end));
  Reader reader(cx, view, "<string>", static_cast<size_t>(start));
  std::optional<Value> form = reader.read();
  if (!form) {
    if (eof_error)
      signal_error(cx, cx.rt.sym.end_of_file, "read-from-string: end of file: no form to read");
    form = eof_value;
  }
  cx.mv[0] = *form;
  cx.mv[1] = Value::fixnum(static_cast<int64_t>(reader.offset()));
  cx.mv_count = 2;
  return *form;
}

// (read stream &optional eof-error-p eof-value): the next form of a string input stream.
Value read_native(Ctx& cx, const Value* args, int nargs) {
  Stream* s = input_stream(cx, args[0]);
  Reader reader(cx, s->buffer, "<stream>", s->pos);
  std::optional<Value> form = reader.read();
  s->pos = reader.offset();
  if (form) return *form;
  if (nargs < 2 || args[1].truthy())
    signal_error(cx, cx.rt.sym.end_of_file, "read: end of file on a string input stream");
  return optional_arg(args, nargs, 2);
}

}  // namespace

void register_text_io(Runtime& rt) {
  register_streams(rt);
  register_format(rt);
  rt.define_special("*print-escape*", Value::object(rt.sym.t));
  rt.define_native("print", print, Arity{1, 2},
                   "(print object &optional stream): a newline, object as prin1 writes it, "
                   "and a space.");
  rt.define_native("prin1", prin1, Arity{1, 2},
                   "(prin1 object &optional stream): writes object so that read reads it back.");
  rt.define_native("princ", princ, Arity{1, 2},
                   "(princ object &optional stream): writes object for people, without escapes.");
  rt.define_native("pprint", pprint, Arity{1, 2},
                   "(pprint object &optional stream): a newline and object as prin1 writes it.");
  rt.define_native("write", write, Arity::at_least(1),
                   "(write object &key stream escape): prints object; escape defaults to "
                   "*print-escape*.");
  rt.define_native("write-to-string", write_to_string, Arity::at_least(1),
                   "(write-to-string object &key escape): object printed to a string.");
  rt.define_native("prin1-to-string", prin1_to_string, 1, "Returns object printed as prin1 would.");
  rt.define_native("princ-to-string", princ_to_string, 1, "Returns object printed as princ would.");
  rt.define_native("terpri", terpri, Arity{0, 1}, "Writes a newline.");
  rt.define_native("write-string", write_string_native, Arity::at_least(1),
                   "(write-string string &optional stream &key start end)");
  rt.define_native("write-line", write_line, Arity::at_least(1),
                   "(write-line string &optional stream &key start end): write-string and a "
                   "newline.");
  rt.define_native("write-char", write_char, Arity{1, 2}, "(write-char char &optional stream)");
  rt.define_native("read-from-string", read_from_string_native, Arity::at_least(1),
                   "(read-from-string string &optional eof-error-p eof-value &key start end): "
                   "the form read and the index after it.");
  rt.define_native("read", read_native, Arity{1, 4},
                   "(read stream &optional eof-error-p eof-value): the next form of a string "
                   "input stream.");
}

}  // namespace arplan
