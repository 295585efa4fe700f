// The reader's syntax: lists and dotted pairs, quote-like prefixes, strings, characters,
// integers and floats, symbols with | | and \ escapes, keywords, #( vectors and #| |# comments.
// Open lists live on an explicit stack, so deep nesting costs heap, not C stack.
#include "runtime/reader.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

namespace arplan {

namespace {

bool is_whitespace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_terminating(char c) {
  return is_whitespace(c) || c == '(' || c == ')' || c == '\'' || c == '`' || c == ',' ||
         c == '"' || c == ';';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_exponent_marker(char c) { return c != '\0' && std::strchr("eEdDfFsSlL", c) != nullptr; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); i++)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

enum class NumberKind { None, Integer, Float, Ratio };

// CL's number syntax, restricted to what the runtime has: decimal integers (a trailing '.'
// allowed) and decimal floats with an optional exponent. Ratios are recognised only to reject
// them clearly instead of reading "1/2" as a symbol.
NumberKind classify_number(std::string_view s) {
  size_t i = 0, n = s.size();
  if (i < n && (s[i] == '+' || s[i] == '-')) i++;
  size_t int_digits = 0;
  while (i < n && is_digit(s[i])) i++, int_digits++;
  if (i == n) return int_digits ? NumberKind::Integer : NumberKind::None;
  if (s[i] == '/' && int_digits) {
    size_t j = i + 1, den = 0;
    while (j < n && is_digit(s[j])) j++, den++;
    return (j == n && den) ? NumberKind::Ratio : NumberKind::None;
  }
  size_t frac_digits = 0;
  if (s[i] == '.') {
    i++;
    while (i < n && is_digit(s[i])) i++, frac_digits++;
    if (i == n) {
      if (frac_digits) return NumberKind::Float;
      return int_digits ? NumberKind::Integer : NumberKind::None;
    }
  }
  if ((!int_digits && !frac_digits) || !is_exponent_marker(s[i])) return NumberKind::None;
  i++;
  if (i < n && (s[i] == '+' || s[i] == '-')) i++;
  size_t exp_digits = 0;
  while (i < n && is_digit(s[i])) i++, exp_digits++;
  return (exp_digits && i == n) ? NumberKind::Float : NumberKind::None;
}

int digit_value(char c) {
  if (is_digit(c)) return c - '0';
  c = lower(c);
  if (c >= 'a' && c <= 'z') return c - 'a' + 10;
  return 99;
}

// Parses [+-]digits in `radix` into a fixnum; false on bad syntax, *too_large on overflow.
bool parse_integer(std::string_view s, int radix, int64_t* out, bool* too_large) {
  *too_large = false;
  size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  if (i < s.size() && s.back() == '.' && radix == 10) s.remove_suffix(1);
  if (i == s.size()) return false;
  // Magnitudes up to 2^61 fit when negative, 2^61 - 1 when positive.
  uint64_t limit = negative ? uint64_t{1} << 61 : (uint64_t{1} << 61) - 1;
  uint64_t acc = 0;
  for (; i < s.size(); i++) {
    int d = digit_value(s[i]);
    if (d >= radix) return false;
    if (acc > (limit - static_cast<uint64_t>(d)) / static_cast<uint64_t>(radix)) {
      *too_large = true;
      return true;
    }
    acc = acc * static_cast<uint64_t>(radix) + static_cast<uint64_t>(d);
  }
  *out = negative ? -static_cast<int64_t>(acc - 1) - 1 : static_cast<int64_t>(acc);
  return true;
}

struct CharName {
  const char* name;
  uint32_t code;
};
constexpr CharName kCharNames[] = {
    {"space", 32}, {"newline", 10}, {"linefeed", 10}, {"tab", 9},      {"return", 13},
    {"nul", 0},    {"null", 0},     {"backspace", 8}, {"rubout", 127}, {"delete", 127},
    {"page", 12},  {"escape", 27},  {"esc", 27},      {"bell", 7},
};

// Decodes one UTF-8 sequence that spans all of `s`; false if `s` is not exactly one.
bool decode_utf8(std::string_view s, uint32_t* code) {
  auto b = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
  size_t n = s.empty() ? 0 : b(0) < 0x80 ? 1 : b(0) >= 0xF0 ? 4 : b(0) >= 0xE0 ? 3 : 2;
  if (n == 0 || s.size() != n) return false;
  if (n == 1) return *code = b(0), true;
  uint32_t c = b(0) & (0x7F >> n);
  for (size_t i = 1; i < n; i++) {
    if ((b(i) & 0xC0) != 0x80) return false;
    c = (c << 6) | (b(i) & 0x3F);
  }
  *code = c;
  return true;
}

}  // namespace

bool token_is_number(std::string_view token) { return classify_number(token) != NumberKind::None; }

Reader::Reader(Ctx& cx, std::string_view text, std::string_view file_name, size_t start)
    : Reader(cx, text, cx.rt.intern_file_name(file_name), start) {}

Reader::Reader(Ctx& cx, std::string_view text, const std::string* file, size_t start)
    : cx_(cx), text_(text), file_(file), pos_(start < text.size() ? start : text.size()) {}

void Reader::advance() {
  char c = text_[pos_++];
  if (c == '\n') {
    line_++;
    col_ = 1;
  } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
    col_++;  // a UTF-8 continuation byte does not start a new column
  }
}

void Reader::fail(uint32_t line, uint32_t col, std::string_view what) {
  signal_error(
      cx_, cx_.rt.sym.reader_error,
      *file_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + std::string(what));
}

void Reader::fail_eof(uint32_t line, uint32_t col, std::string_view what) {
  signal_error(
      cx_, cx_.rt.sym.end_of_file,
      *file_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + std::string(what));
}

void Reader::skip_atmosphere() {
  while (!at_end()) {
    char c = peek();
    if (is_whitespace(c)) {
      advance();
    } else if (c == ';') {
      while (!at_end() && peek() != '\n') advance();
    } else if (c == '#' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '|') {
      uint32_t line = line_, col = col_;
      advance();
      advance();
      int depth = 1;
      while (depth > 0) {
        if (at_end()) fail_eof(line, col, "end of file inside a #| comment opened here");
        char d = peek();
        advance();
        if (d == '|' && !at_end() && peek() == '#') {
          advance();
          depth--;
        } else if (d == '#' && !at_end() && peek() == '|') {
          advance();
          depth++;
        }
      }
    } else {
      return;
    }
  }
}

bool Reader::read_token() {
  token_.clear();
  bool escaped = false;
  while (!at_end()) {
    char c = peek();
    if (c == '\\') {
      uint32_t line = line_, col = col_;
      advance();
      if (at_end()) fail_eof(line, col, "end of file after \\");
      token_ += peek();
      advance();
      escaped = true;
    } else if (c == '|') {
      uint32_t line = line_, col = col_;
      advance();
      escaped = true;
      for (;;) {
        if (at_end()) fail_eof(line, col, "end of file inside |...| opened here");
        char d = peek();
        advance();
        if (d == '|') break;
        if (d == '\\') {
          if (at_end()) fail_eof(line, col, "end of file inside |...| opened here");
          d = peek();
          advance();
        }
        token_ += d;
      }
    } else if (is_terminating(c)) {
      break;
    } else {
      token_ += c;
      advance();
    }
  }
  return escaped;
}

Value Reader::read_string() {
  uint32_t line = line_, col = col_;
  advance();  // the opening quote
  token_.clear();
  for (;;) {
    if (at_end()) fail_eof(line, col, "end of file inside a string opened here");
    char c = peek();
    advance();
    if (c == '"') break;
    if (c == '\\') {
      if (at_end()) fail_eof(line, col, "end of file inside a string opened here");
      c = peek();  // CL: a backslash makes the next character literal, whatever it is
      advance();
    }
    token_ += c;
  }
  return cx_.rt.make_string(token_);
}

Value Reader::read_character(uint32_t line, uint32_t col) {
  // The first character is taken whatever it is (#\( #\space), then a name may follow.
  if (at_end()) fail_eof(line, col, "end of file after #\\");
  token_.clear();
  token_ += peek();
  advance();
  while (!at_end() && (static_cast<unsigned char>(peek()) & 0xC0) == 0x80) {
    token_ += peek();
    advance();
  }
  while (!at_end() && !is_terminating(peek())) {
    token_ += peek();
    advance();
  }
  uint32_t code;
  if (decode_utf8(token_, &code)) return Value::character(code);
  for (const CharName& n : kCharNames)
    if (equal_ignoring_case(token_, n.name)) return Value::character(n.code);
  if (token_.size() > 2 && lower(token_[0]) == 'u' && token_[1] == '+') {
    int64_t n;
    bool too_large;
    std::string_view hex = std::string_view(token_).substr(2);
    if (hex[0] != '+' && hex[0] != '-' && parse_integer(hex, 16, &n, &too_large) && !too_large &&
        n <= 0x10FFFF)
      return Value::character(static_cast<uint32_t>(n));
  }
  fail(line, col, "unknown character name #\\" + token_);
}

Value Reader::read_radix_integer(int radix, uint32_t line, uint32_t col) {
  read_token();
  int64_t n;
  bool too_large;
  if (!token_.empty() && token_.back() == '.') fail(line, col, "bad number in radix syntax");
  if (!parse_integer(token_, radix, &n, &too_large))
    fail(line, col, "bad digits for radix " + std::to_string(radix) + ": " + token_);
  if (too_large) fail(line, col, "integer too large: " + token_);
  return Value::fixnum(n);
}

Value Reader::parse_token(bool escaped, uint32_t line, uint32_t col) {
  Runtime& rt = cx_.rt;
  if (!escaped) {
    switch (classify_number(token_)) {
      case NumberKind::Integer: {
        int64_t n;
        bool too_large;
        parse_integer(token_, 10, &n, &too_large);
        if (too_large) fail(line, col, "integer too large: " + token_);
        return Value::fixnum(n);
      }
      case NumberKind::Float: {
        std::string buf;  // from_chars wants no '+' and only 'e' as the exponent marker
        for (char c : token_)
          if (c != '+' || !buf.empty()) buf += is_exponent_marker(c) ? 'e' : c;
        if (!buf.empty() && buf[0] == 'e') buf.insert(0, 1, '0');
        double d = 0;
        auto [p, ec] = std::from_chars(buf.data(), buf.data() + buf.size(), d);
        if (ec != std::errc() || p != buf.data() + buf.size())
          fail(line, col, "float out of range: " + token_);
        return rt.make_float(d);
      }
      case NumberKind::Ratio:
        fail(line, col, "ratios are not supported: " + token_);
      case NumberKind::None:
        break;
    }
    if (token_.find_first_not_of('.') == std::string::npos)
      fail(line, col, "a token of only dots: " + token_);
    if (token_ == "nil") return Value::nil();
  }
  return Value::object(rt.intern(token_));
}

Value Reader::make_cons(Value car, uint32_t line, uint32_t col) {
  Value c = cx_.rt.cons(car, Value::nil());
  cx_.rt.note_position(c, SourcePos{file_, line, col});
  return c;
}

void Reader::push_frame(Frame::Kind kind, uint32_t line, uint32_t col, Symbol* wrapper) {
  Frame f{};
  f.kind = kind;
  f.line = line;
  f.col = col;
  f.wrapper = wrapper;
  stack_.push_back(f);
}

Value Reader::finish_list(Frame& f) {
  if (f.kind == Frame::Vector) {
    Value v = cx_.rt.make_vector(f.count);
    std::copy(items_.end() - static_cast<ptrdiff_t>(f.count), items_.end(),
              v.as<Vector>()->items.begin());
    items_.resize(items_.size() - f.count);
    return v;
  }
  if (f.dot == Frame::HaveTail) f.last.as<Cons>()->cdr = f.tail;
  return f.head;
}

// Dispatching macro characters after '#'. Returns a datum, or nullopt when a frame was pushed
// (#' and #( open forms that later data complete).
std::optional<Value> Reader::read_dispatch(uint32_t line, uint32_t col) {
  advance();  // '#'
  if (at_end()) fail_eof(line, col, "end of file after #");
  char c = peek();
  if (is_digit(c)) {
    int radix = 0;
    while (!at_end() && is_digit(peek()) && radix <= 36) {
      radix = radix * 10 + (peek() - '0');
      advance();
    }
    if (at_end() || lower(peek()) != 'r') fail(line, col, "unsupported # syntax");
    advance();
    if (radix < 2 || radix > 36) fail(line, col, "radix must be between 2 and 36");
    return read_radix_integer(radix, line, col);
  }
  advance();
  switch (c) {
    case '\'':
      push_frame(Frame::Wrap, line, col, cx_.rt.sym.function);
      return std::nullopt;
    case '(':
      push_frame(Frame::Vector, line, col);
      return std::nullopt;
    case '\\':
      return read_character(line, col);
    case ':': {
      read_token();
      return cx_.rt.make_symbol(token_);
    }
    case 'x':
    case 'X':
      return read_radix_integer(16, line, col);
    case 'b':
    case 'B':
      return read_radix_integer(2, line, col);
    case 'o':
    case 'O':
      return read_radix_integer(8, line, col);
    case '+':
    case '-':
      fail(line, col, std::string("#") + c + " feature expressions are unsupported");
    case '.':
      fail(line, col, "#. read-time evaluation is unsupported");
    default:
      fail(line, col, std::string("unsupported dispatch macro #") + c);
  }
}

std::optional<Value> Reader::read() {
  Runtime& rt = cx_.rt;
  stack_.clear();
  items_.clear();
  for (;;) {
    skip_atmosphere();
    if (at_end()) {
      if (stack_.empty()) return std::nullopt;
      const Frame& f = stack_.back();
      const char* what = f.kind == Frame::Wrap ? "end of file after a quote-like prefix here"
                                               : "end of file inside a list opened here";
      fail_eof(f.line, f.col, what);
    }
    uint32_t line = line_, col = col_;
    char c = peek();
    Value datum;
    bool was_token = false;
    switch (c) {
      case '(':
        advance();
        push_frame(Frame::List, line, col);
        continue;
      case ')': {
        if (stack_.empty()) fail(line, col, "unexpected ')'");
        Frame& f = stack_.back();
        if (f.kind == Frame::Wrap) fail(line, col, "expected a form after the prefix, got ')'");
        if (f.dot == Frame::WantTail) fail(line, col, "expected a form after '.', got ')'");
        advance();
        datum = finish_list(f);
        line = f.line;  // a list's position is its opener's
        col = f.col;
        stack_.pop_back();
        break;
      }
      case '\'':
      case '`':
        advance();
        push_frame(Frame::Wrap, line, col, c == '\'' ? rt.sym.quote : rt.sym.quasiquote);
        continue;
      case ',':
        advance();
        if (!at_end() && peek() == '@') {
          advance();
          push_frame(Frame::Wrap, line, col, rt.sym.unquote_splicing);
        } else {
          push_frame(Frame::Wrap, line, col, rt.sym.unquote);
        }
        continue;
      case '"':
        datum = read_string();
        break;
      case '#': {
        if (auto v = read_dispatch(line, col)) {
          datum = *v;
          break;
        }
        continue;
      }
      default: {
        bool keyword = c == ':';
        if (keyword) advance();
        bool escaped = read_token();
        was_token = true;
        if (keyword) {
          if (token_.empty() && !escaped) fail(line, col, "a keyword needs a name");
          datum = rt.keyword(token_);
        } else if (!escaped && token_ == ".") {
          Frame* f = stack_.empty() ? nullptr : &stack_.back();
          if (!f || f->kind != Frame::List || f->count == 0 || f->dot != Frame::NoDot)
            fail(line, col, "unexpected '.'");
          f->dot = Frame::WantTail;
          continue;
        } else {
          datum = parse_token(escaped, line, col);
        }
        break;
      }
    }
    // Hand the datum to the innermost open form; wrappers close as soon as they have one.
    for (;;) {
      if (stack_.empty()) {
        if (was_token && !at_end() && is_whitespace(peek())) advance();
        return datum;
      }
      Frame& f = stack_.back();
      if (f.kind == Frame::Wrap) {
        Value inner = make_cons(datum, f.line, f.col);
        Value outer = make_cons(Value::object(f.wrapper), f.line, f.col);
        outer.as<Cons>()->cdr = inner;
        datum = outer;
        line = f.line;
        col = f.col;
        stack_.pop_back();
        continue;
      }
      if (f.dot == Frame::WantTail) {
        f.tail = datum;
        f.dot = Frame::HaveTail;
      } else if (f.dot == Frame::HaveTail) {
        fail(line, col, "more than one form after '.'");
      } else if (f.kind == Frame::Vector) {
        items_.push_back(datum);  // vector elements need no conses, and so no positions
        f.count++;
      } else {
        // The first cell carries the list's position; each later one its element's, so that
        // hosts reading data (world files) can name where a faulty atom is.
        Value cell =
            f.head.is_nil() ? make_cons(datum, f.line, f.col) : make_cons(datum, line, col);
        if (f.head.is_nil())
          f.head = cell;
        else
          f.last.as<Cons>()->cdr = cell;
        f.last = cell;
        f.count++;
      }
      break;
    }
  }
}

Value read_from_string(Ctx& cx, std::string_view text, size_t start, size_t* end) {
  Reader reader(cx, text, "<string>", start);
  std::optional<Value> v = reader.read();
  if (!v) signal_error(cx, cx.rt.sym.end_of_file, "<string>:1:1: end of file: no form to read");
  if (end) *end = reader.offset();
  return *v;
}

}  // namespace arplan
