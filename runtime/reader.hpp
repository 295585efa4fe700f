// The Lisp reader: source text to forms. It records where every list it makes came from, so
// that errors in code can name FILE:LINE:COL. It is iterative (an explicit stack of the lists
// still open), so nesting depth is bounded by memory, never by the C stack.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/runtime.hpp"

namespace arplan {

class Reader {
 public:
  // Keeps a view of `text`, not a copy: the caller keeps it alive and unchanged while reading.
  // Reading starts at byte `start`, which counts as line 1, column 1.
  Reader(Ctx& cx, std::string_view text, std::string_view file_name, size_t start = 0);
  // The same, for a file name already interned (a library's, see LispLibraries).
  Reader(Ctx& cx, std::string_view text, const std::string* file, size_t start = 0);

  // The next form; nullopt when only whitespace and comments are left. Signals reader-error
  // on bad syntax and end-of-file when a form is left open, both as "FILE:LINE:COL: what".
  // Allocates but never calls Lisp, so it never collects garbage.
  std::optional<Value> read();

  // Bytes of `text` consumed so far (an index into the whole of `text`). After a top-level
  // symbol or number, the one whitespace character that ended it is consumed too, as CL's
  // read-from-string does.
  size_t offset() const { return pos_; }

 private:
  struct Frame {
    enum Kind : uint8_t { List, Vector, Wrap } kind;
    enum Dot : uint8_t { NoDot, WantTail, HaveTail } dot = NoDot;
    uint32_t line, col;  // of the opener
    Value head, last, tail;
    Symbol* wrapper = nullptr;  // quote, function, quasiquote, ... for Wrap frames
    size_t count = 0;           // elements so far
  };

  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }
  void advance();
  void skip_atmosphere();  // whitespace and comments
  bool read_token();       // into token_; returns whether any character was escaped
  Value read_string();
  Value read_character(uint32_t line, uint32_t col);
  Value read_radix_integer(int radix, uint32_t line, uint32_t col);
  Value parse_token(bool escaped, uint32_t line, uint32_t col);
  std::optional<Value> read_dispatch(uint32_t line, uint32_t col);  // after '#'
  Value finish_list(Frame& f);
  Value make_cons(Value car, uint32_t line, uint32_t col);
  void push_frame(Frame::Kind kind, uint32_t line, uint32_t col, Symbol* wrapper = nullptr);

  [[noreturn]] void fail(uint32_t line, uint32_t col, std::string_view what);
  [[noreturn]] void fail_eof(uint32_t line, uint32_t col, std::string_view what);

  Ctx& cx_;
  std::string_view text_;
  const std::string* file_;
  size_t pos_;
  uint32_t line_ = 1, col_ = 1;
  std::vector<Frame> stack_;
  std::vector<Value> items_;  // elements of the open #( vectors, innermost last
  std::string token_;
};

// Reads one form from text[start..]; *end (when given) receives the index after it. Signals
// end-of-file when there is no form. Positions name the file "<string>".
Value read_from_string(Ctx& cx, std::string_view text, size_t start, size_t* end);

// True when `token`, read without escapes, would be a number (or the unsupported ratio
// syntax): the printer escapes symbols with such names so that they read back as symbols.
bool token_is_number(std::string_view token);

}  // namespace arplan
