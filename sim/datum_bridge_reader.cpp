// TEMPORARY BRIDGE (see datum_bridge_reader.hpp): a recursive-descent reader of the subset of
// s-expressions that world files use. Nesting is capped so hostile input cannot exhaust the stack.
#include "sim/datum_bridge_reader.hpp"

#include <cctype>
#include <charconv>

namespace arplan::sim {

const char* datum_kind_name(Datum::Kind k) {
  switch (k) {
    case Datum::Kind::List:
      return "a list";
    case Datum::Kind::Symbol:
      return "a symbol";
    case Datum::Kind::Number:
      return "a number";
    case Datum::Kind::String:
      return "a string";
  }
  return "a datum";
}

namespace {

constexpr int kMaxDepth = 64;

class Parser {
 public:
  explicit Parser(std::string_view t) : text_(t) {}

  std::vector<Datum> all() {
    std::vector<Datum> out;
    for (skip(); pos_ < text_.size(); skip()) out.push_back(datum(0));
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& m) const { throw DatumSyntaxError(m, line_, col_); }

  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  char next() {
    const char c = text_[pos_++];
    if (c == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    return c;
  }

  void skip() {
    while (pos_ < text_.size()) {
      const char c = peek();
      if (c == ';') {
        while (pos_ < text_.size() && peek() != '\n') next();
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        next();
      } else {
        return;
      }
    }
  }

  static bool delimiter(char c) {
    return c == '\0' || c == '(' || c == ')' || c == '"' || c == ';' ||
           std::isspace(static_cast<unsigned char>(c));
  }

  Datum datum(int depth) {
    Datum d;
    d.line = line_;
    d.col = col_;
    const char c = peek();
    if (c == '(') {
      if (depth >= kMaxDepth) fail("lists nested too deeply");
      next();
      for (skip(); peek() != ')'; skip()) {
        if (pos_ >= text_.size()) {
          line_ = d.line;
          col_ = d.col;
          fail("this list is never closed: expected ')'");
        }
        d.items.push_back(datum(depth + 1));
      }
      next();
      return d;
    }
    if (c == ')') fail("unexpected ')'");
    if (c == '"') {
      next();
      d.kind = Datum::Kind::String;
      while (peek() != '"') {
        if (pos_ >= text_.size()) fail("this string is never closed: expected '\"'");
        if (peek() == '\\') next();
        if (pos_ >= text_.size()) fail("this string is never closed: expected '\"'");
        d.text += next();
      }
      next();
      return d;
    }
    if (c == '\'' || c == '`' || c == ',' || c == '#') {
      fail(std::string("'") + c + "' is not used in world files");
    }
    std::string token;
    while (!delimiter(peek())) token += next();
    double v = 0;
    const char* b = token.data();
    const char* e = b + token.size();
    const char* start = (b != e && *b == '+') ? b + 1 : b;
    const auto [ptr, ec] = std::from_chars(start, e, v);
    if (ec == std::errc() && ptr == e && start != e) {
      d.kind = Datum::Kind::Number;
      d.number = v;
    } else {
      d.kind = Datum::Kind::Symbol;
      d.text = token;
    }
    return d;
  }

  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
};

}  // namespace

std::vector<Datum> bridge_read_datums(std::string_view text) { return Parser(text).all(); }

}  // namespace arplan::sim
