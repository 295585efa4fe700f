// The narrow interface between a reader of s-expressions and the world-file converter: a parsed
// datum tree with source positions. The runtime's Lisp reader feeds it through world_reader.hpp,
// and tests can build trees by hand, so the converter does not depend on the runtime's value
// representation.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace arplan::sim {

struct Datum {
  enum class Kind { List, Symbol, Number, String };
  Kind kind = Kind::List;
  std::string text;  // a symbol's name (keywords keep their colon) or a string's contents
  double number = 0;
  std::vector<Datum> items;  // a list's elements
  int line = 0, col = 0;     // where the datum starts, 1-based

  bool is_list() const { return kind == Kind::List; }
  bool is_number() const { return kind == Kind::Number; }
  bool is_symbol() const { return kind == Kind::Symbol; }
  bool is_symbol(std::string_view s) const { return kind == Kind::Symbol && text == s; }
  bool is_keyword() const { return kind == Kind::Symbol && !text.empty() && text[0] == ':'; }
};

// "a list", "a symbol", ... for error messages.
const char* datum_kind_name(Datum::Kind k);

}  // namespace arplan::sim
