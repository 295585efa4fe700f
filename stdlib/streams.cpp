// Stream objects and their natives. Output streams keep the column of the next character in
// Stream::pos, so fresh-line and ~& know whether a line is open without asking the OS; output
// that bypasses the stream objects (a host writing to std::cout itself) is not seen.
#include "stdlib/streams.hpp"

#include <ostream>

namespace arplan {

namespace {

Value boolean(Runtime& rt, bool b) { return b ? Value::object(rt.sym.t) : Value::nil(); }

Value two_values(Ctx& cx, Value a, Value b) {
  cx.mv[0] = a;
  cx.mv[1] = b;
  cx.mv_count = 2;
  return a;
}

// The CL convention of the reading functions: signal end-of-file, or return eof-value.
Value at_eof(Ctx& cx, const char* who, const Value* args, int nargs, int eof_error_index) {
  bool error = nargs <= eof_error_index || args[eof_error_index].truthy();
  if (error) signal_error(cx, cx.rt.sym.end_of_file, std::string(who) + ": end of file");
  return nargs > eof_error_index + 1 ? args[eof_error_index + 1] : Value::nil();
}

Value make_string_output_stream(Ctx& cx, const Value*, int) {
  return make_stream(cx.rt, Stream::StringOut);
}

Value get_output_stream_string(Ctx& cx, const Value* args, int) {
  if (!args[0].is(Type::Stream) || args[0].as<Stream>()->kind != Stream::StringOut)
    type_error(cx, args[0], "a string output stream");
  Stream* s = args[0].as<Stream>();
  Value result = cx.rt.make_string(s->buffer);
  s->buffer.clear();  // CL: the stream starts afresh after each call
  s->pos = 0;
  return result;
}

Value make_string_input_stream(Ctx& cx, const Value* args, int nargs) {
  const std::string& text = as_string(cx, args[0])->data;
  int64_t start = nargs > 1 ? as_fixnum(cx, args[1]) : 0;
  int64_t end =
      nargs > 2 && args[2].truthy() ? as_fixnum(cx, args[2]) : static_cast<int64_t>(text.size());
  if (start < 0 || end < start || end > static_cast<int64_t>(text.size()))
    signal_error(cx, cx.rt.sym.error,
                 "make-string-input-stream: bounds " + std::to_string(start) + ".." +
                     std::to_string(end) + " do not fit a string of length " +
                     std::to_string(text.size()));
  return make_stream(
      cx.rt, Stream::StringIn,
      std::string_view(text).substr(static_cast<size_t>(start), static_cast<size_t>(end - start)));
}

Value read_line(Ctx& cx, const Value* args, int nargs) {
  Stream* s = input_stream(cx, nargs > 0 ? args[0] : Value::nil());
  if (s->pos >= s->buffer.size()) return at_eof(cx, "read-line", args, nargs, 1);
  size_t nl = s->buffer.find('\n', s->pos);
  bool missing_newline = nl == std::string::npos;
  size_t end = missing_newline ? s->buffer.size() : nl;
  Value line = cx.rt.make_string(std::string_view(s->buffer).substr(s->pos, end - s->pos));
  s->pos = missing_newline ? end : end + 1;
  return two_values(cx, line, boolean(cx.rt, missing_newline));
}

Value read_char(Ctx& cx, const Value* args, int nargs) {
  Stream* s = input_stream(cx, nargs > 0 ? args[0] : Value::nil());
  if (s->pos >= s->buffer.size()) return at_eof(cx, "read-char", args, nargs, 1);
  return Value::character(static_cast<unsigned char>(s->buffer[s->pos++]));
}

// (peek-char &optional peek-type stream eof-error-p eof-value): peek-type nil peeks at the
// next character, t skips whitespace first, a character skips up to that character.
Value peek_char(Ctx& cx, const Value* args, int nargs) {
  Value type = nargs > 0 ? args[0] : Value::nil();
  Stream* s = input_stream(cx, nargs > 1 ? args[1] : Value::nil());
  const std::string& b = s->buffer;
  auto skip = [&](char c) {
    if (type.is_char())
      return static_cast<uint32_t>(static_cast<unsigned char>(c)) != type.as_char();
    return type.truthy() && (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f');
  };
  while (s->pos < b.size() && skip(b[s->pos])) s->pos++;
  if (s->pos >= b.size()) return at_eof(cx, "peek-char", args, nargs, 2);
  return Value::character(static_cast<unsigned char>(b[s->pos]));
}

Value unread_char(Ctx& cx, const Value* args, int nargs) {
  if (!args[0].is_char()) type_error(cx, args[0], "a character");
  Stream* s = input_stream(cx, nargs > 1 ? args[1] : Value::nil());
  if (s->pos == 0 || static_cast<unsigned char>(s->buffer[s->pos - 1]) != args[0].as_char())
    signal_error(cx, cx.rt.sym.error, "unread-char: the character was not the last one read");
  s->pos--;
  return Value::nil();
}

Value finish_output(Ctx& cx, const Value* args, int nargs) {
  Stream* s = output_stream(cx, nargs > 0 ? args[0] : Value::nil());
  if (s->kind == Stream::StdOut) cx.rt.output->flush();
  if (s->kind == Stream::StdErr) cx.rt.errors->flush();
  return Value::nil();
}

Value fresh_line(Ctx& cx, const Value* args, int nargs) {
  Value stream = nargs > 0 ? args[0] : Value::nil();
  if (at_line_start(cx, stream)) return Value::nil();
  write_string(cx, stream, "\n");
  return Value::object(cx.rt.sym.t);
}

Value streamp(Ctx& cx, const Value* args, int) { return boolean(cx.rt, args[0].is(Type::Stream)); }

Value input_stream_p(Ctx& cx, const Value* args, int) {
  if (!args[0].is(Type::Stream)) type_error(cx, args[0], "a stream");
  return boolean(cx.rt, args[0].as<Stream>()->kind == Stream::StringIn);
}

Value output_stream_p(Ctx& cx, const Value* args, int) {
  if (!args[0].is(Type::Stream)) type_error(cx, args[0], "a stream");
  return boolean(cx.rt, args[0].as<Stream>()->kind != Stream::StringIn);
}

Value close_stream(Ctx& cx, const Value* args, int) {
  if (!args[0].is(Type::Stream)) type_error(cx, args[0], "a stream");
  return Value::object(cx.rt.sym.t);
}

}  // namespace

Value make_stream(Runtime& rt, Stream::Kind kind, std::string_view contents) {
  Stream* s = rt.heap().make<Stream>(Type::Stream);
  s->kind = kind;
  s->buffer.assign(contents);
  s->pos = 0;
  rt.heap().note_external(contents.size());
  return Value::object(s);
}

Value standard_output(Ctx& cx) { return cx.symbol_value(cx.rt.sym.standard_output); }

Stream* output_stream(Ctx& cx, Value designator) {
  Value v = designator;
  if (v.is_nil() || v == Value::object(cx.rt.sym.t)) v = standard_output(cx);
  if (!v.is(Type::Stream) || v.as<Stream>()->kind == Stream::StringIn)
    type_error(cx, v, "an output stream");
  return v.as<Stream>();
}

Stream* input_stream(Ctx& cx, Value stream) {
  if (!stream.is(Type::Stream) || stream.as<Stream>()->kind != Stream::StringIn)
    type_error(cx, stream, "a string input stream");
  return stream.as<Stream>();
}

void write_string(Ctx& cx, Value stream, std::string_view s) {
  Stream* st = output_stream(cx, stream);
  if (s.empty()) return;
  switch (st->kind) {
    case Stream::StdOut:
      cx.rt.output->write(s.data(), static_cast<std::streamsize>(s.size()));
      break;
    case Stream::StdErr:
      cx.rt.errors->write(s.data(), static_cast<std::streamsize>(s.size()));
      break;
    case Stream::StringOut:
      st->buffer.append(s);
      cx.rt.heap().note_external(s.size());
      break;
    case Stream::StringIn:
      break;  // output_stream() refused it
  }
  size_t nl = s.rfind('\n');
  st->pos = nl == std::string_view::npos ? st->pos + s.size() : s.size() - nl - 1;
}

bool at_line_start(Ctx& cx, Value stream) { return output_stream(cx, stream)->pos == 0; }

size_t output_column(Ctx& cx, Value stream) { return output_stream(cx, stream)->pos; }

void register_streams(Runtime& rt) {
  rt.define_special("*standard-output*", make_stream(rt, Stream::StdOut));
  rt.define_special("*error-output*", make_stream(rt, Stream::StdErr));
  rt.define_native("make-string-output-stream", make_string_output_stream, 0,
                   "Returns a stream that collects what is written to it.");
  rt.define_native("get-output-stream-string", get_output_stream_string, 1,
                   "Returns what was written to a string output stream since the last call, "
                   "and empties it.");
  rt.define_native("make-string-input-stream", make_string_input_stream, Arity{1, 3},
                   "(make-string-input-stream string &optional start end): a stream reading "
                   "the characters of string.");
  rt.define_native("read-line", read_line, Arity{1, 4},
                   "(read-line stream &optional eof-error-p eof-value): the next line without "
                   "its newline, and whether the newline was missing.");
  rt.define_native("read-char", read_char, Arity{1, 4},
                   "(read-char stream &optional eof-error-p eof-value): the next character.");
  rt.define_native("peek-char", peek_char, Arity{2, 5},
                   "(peek-char peek-type stream &optional eof-error-p eof-value): the next "
                   "character, left unread; peek-type t skips whitespace first.");
  rt.define_native("unread-char", unread_char, Arity{2, 2},
                   "(unread-char char stream): puts back the character just read.");
  rt.define_native("finish-output", finish_output, Arity{0, 1},
                   "Flushes buffered output of a stream (default *standard-output*).");
  rt.define_native("force-output", finish_output, Arity{0, 1},
                   "Flushes buffered output of a stream (default *standard-output*).");
  rt.define_native("fresh-line", fresh_line, Arity{0, 1},
                   "Starts a new line unless the stream is already at the start of one; "
                   "returns t if it wrote a newline.");
  rt.define_native("streamp", streamp, 1, "True if the argument is a stream.");
  rt.define_native("input-stream-p", input_stream_p, 1, "True for an input stream.");
  rt.define_native("output-stream-p", output_stream_p, 1, "True for an output stream.");
  rt.define_native("close", close_stream, Arity{1, 3},
                   "Closes a stream; string and standard streams need nothing, so returns t.");
}

}  // namespace arplan
