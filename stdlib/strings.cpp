// Strings and characters. A string holds bytes and a character is a code point; the case and
// class predicates know ASCII, and other characters pass through unchanged, so UTF-8 text
// survives every function here.
#include <string>
#include <string_view>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"
#include "stdlib/registry.hpp"
#include "stdlib/sequence.hpp"

namespace arplan {

namespace {

inline Value t(Ctx& cx) { return Value::object(cx.rt.sym.t); }
inline Value boolean(Ctx& cx, bool b) { return b ? t(cx) : Value::nil(); }

inline bool is_upper(uint32_t c) { return c >= 'A' && c <= 'Z'; }
inline bool is_lower(uint32_t c) { return c >= 'a' && c <= 'z'; }
inline bool is_alpha(uint32_t c) { return is_upper(c) || is_lower(c); }
inline bool is_digit(uint32_t c) { return c >= '0' && c <= '9'; }
inline uint32_t upcase(uint32_t c) { return is_lower(c) ? c - 'a' + 'A' : c; }
inline uint32_t downcase(uint32_t c) { return is_upper(c) ? c - 'A' + 'a' : c; }
inline char upcase_byte(char c) { return static_cast<char>(upcase(static_cast<unsigned char>(c))); }
inline char downcase_byte(char c) {
  return static_cast<char>(downcase(static_cast<unsigned char>(c)));
}

inline uint32_t as_char(Ctx& cx, Value v) {
  if (!v.is_char()) type_error(cx, v, "a character");
  return v.as_char();
}

// A string designator's text: a string, a symbol's name, or a single character.
class Designator {
 public:
  Designator(Ctx& cx, Value v) {
    if (v.is(Type::String)) {
      text_ = v.as<String>()->data;
    } else if (v.is_symbol()) {
      text_ = symbol_name(v);
    } else if (v.is_char() && v.as_char() < 256) {
      byte_ = static_cast<char>(v.as_char());
      text_ = std::string_view(&byte_, 1);
    } else {
      type_error(cx, v, "a string designator (string, symbol or character)");
    }
  }
  Designator(const Designator&) = delete;
  std::string_view text() const { return text_; }

 private:
  char byte_ = 0;
  std::string_view text_;
};

Value string_(Ctx& cx, const Value* a, int) {
  if (a[0].is(Type::String)) return a[0];
  Designator d(cx, a[0]);
  return cx.rt.make_string(d.text());
}

Value make_string_(Ctx& cx, const Value* a, int n) {
  size_t len = index_arg(cx, a[0]);
  Keywords kw(cx, a, n, 1, {Kw::InitialElement, Kw::ElementType});
  char fill = kw.has(Kw::InitialElement) ? string_byte(cx, kw.get(Kw::InitialElement)) : ' ';
  cx.rt.reserve(cx, len);
  return cx.rt.make_string(std::string(len, fill));
}

size_t checked_index(Ctx& cx, Value index, size_t size) {
  size_t i = index_arg(cx, index);
  if (i >= size) {
    signal_error(cx, cx.rt.sym.type_error,
                 "index " + std::to_string(i) + " is out of bounds for a string of length " +
                     std::to_string(size));
  }
  return i;
}
Value char_(Ctx& cx, const Value* a, int) {
  const std::string& s = as_string(cx, a[0])->data;
  return char_value(s[checked_index(cx, a[1], s.size())]);
}
Value setchar_(Ctx& cx, const Value* a, int) {
  std::string& s = as_string(cx, a[0])->data;
  s[checked_index(cx, a[1], s.size())] = string_byte(cx, a[2]);
  return a[2];
}

// --- comparison: the index where the strings part, and how they compare there.
struct Comparison {
  size_t mismatch;  // index into string1
  int order;        // -1, 0, 1
};

template <bool FoldCase>
Comparison compare_strings(Ctx& cx, const Value* a, int n) {
  Designator d1(cx, a[0]), d2(cx, a[1]);
  Keywords kw(cx, a, n, 2, {Kw::Start1, Kw::End1, Kw::Start2, Kw::End2});
  std::string_view s1 = d1.text(), s2 = d2.text();
  Bounds b1 = resolve_bounds(cx, kw.get(Kw::Start1), kw.get(Kw::End1), s1.size());
  Bounds b2 = resolve_bounds(cx, kw.get(Kw::Start2), kw.get(Kw::End2), s2.size());
  size_t i = b1.start, j = b2.start;
  for (; i < b1.end && j < b2.end; ++i, ++j) {
    unsigned char x = s1[i], y = s2[j];
    if (FoldCase)
      x = static_cast<unsigned char>(downcase(x)), y = static_cast<unsigned char>(downcase(y));
    if (x != y) return {i, x < y ? -1 : 1};
  }
  if (i < b1.end) return {i, 1};
  if (j < b2.end) return {i, -1};
  return {i, 0};
}

enum class Rel { Eq, Ne, Lt, Gt, Le, Ge };

template <Rel R, bool FoldCase>
Value string_compare(Ctx& cx, const Value* a, int n) {
  Comparison c = compare_strings<FoldCase>(cx, a, n);
  bool holds = R == Rel::Eq   ? c.order == 0
               : R == Rel::Ne ? c.order != 0
               : R == Rel::Lt ? c.order < 0
               : R == Rel::Gt ? c.order > 0
               : R == Rel::Le ? c.order <= 0
                              : c.order >= 0;
  if (R == Rel::Eq) return boolean(cx, holds);
  return holds ? Value::fixnum(static_cast<int64_t>(c.mismatch)) : Value::nil();
}

// --- case conversion, on a copy.
enum class Case { Up, Down, Capitalize };

template <Case C>
Value change_case(Ctx& cx, const Value* a, int n) {
  Designator d(cx, a[0]);
  Keywords kw(cx, a, n, 1, {Kw::Start, Kw::End});
  std::string s(d.text());
  Bounds b = resolve_bounds(cx, kw.get(Kw::Start), kw.get(Kw::End), s.size());
  bool in_word = false;
  for (size_t i = b.start; i < b.end; ++i) {
    unsigned char ch = s[i];
    if constexpr (C == Case::Up) {
      s[i] = upcase_byte(s[i]);
    } else if constexpr (C == Case::Down) {
      s[i] = downcase_byte(s[i]);
    } else {
      // Common Lisp: a word is a run of alphanumerics; its first letter goes up, the rest down.
      bool word_char = is_alpha(ch) || is_digit(ch);
      if (word_char) s[i] = in_word ? downcase_byte(s[i]) : upcase_byte(s[i]);
      in_word = word_char;
    }
  }
  return cx.rt.make_string(s);
}

// --- trimming: CHAR-BAG is a sequence of characters.
bool in_bag(Ctx& cx, Value bag, unsigned char c) {
  if (bag.is(Type::String))
    return bag.as<String>()->data.find(static_cast<char>(c)) != std::string::npos;
  bool found = false;
  walk(cx, bag, {0, seq_length(cx, bag)}, false, [&](size_t, Value e) {
    found = e.is_char() && e.as_char() == c;
    return found;
  });
  return found;
}

template <bool Left, bool Right>
Value trim(Ctx& cx, const Value* a, int) {
  Designator d(cx, a[1]);
  std::string_view s = d.text();
  size_t lo = 0, hi = s.size();
  if (Left) {
    while (lo < hi && in_bag(cx, a[0], s[lo])) ++lo;
  }
  if (Right) {
    while (hi > lo && in_bag(cx, a[0], s[hi - 1])) --hi;
  }
  return cx.rt.make_string(s.substr(lo, hi - lo));
}

// --- characters
Value char_code_(Ctx& cx, const Value* a, int) {
  return Value::fixnum(static_cast<int64_t>(as_char(cx, a[0])));
}
Value code_char_(Ctx& cx, const Value* a, int) {
  int64_t code = as_fixnum(cx, a[0]);
  if (code < 0 || code > 0x10FFFF) type_error(cx, a[0], "a character code (0 to #x10FFFF)");
  return Value::character(static_cast<uint32_t>(code));
}
Value char_upcase_(Ctx& cx, const Value* a, int) {
  return Value::character(upcase(as_char(cx, a[0])));
}
Value char_downcase_(Ctx& cx, const Value* a, int) {
  return Value::character(downcase(as_char(cx, a[0])));
}

template <Rel R, bool FoldCase>
Value char_compare(Ctx& cx, const Value* a, int n) {
  auto code = [&](int i) {
    uint32_t c = as_char(cx, a[i]);
    return FoldCase ? downcase(c) : c;
  };
  if constexpr (R == Rel::Ne) {
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (code(i) == code(j)) return Value::nil();
      }
    }
    code(0);
    return t(cx);
  }
  bool ok = true;
  code(0);
  for (int i = 0; i + 1 < n; ++i) {
    uint32_t x = code(i), y = code(i + 1);
    bool holds = R == Rel::Eq   ? x == y
                 : R == Rel::Lt ? x < y
                 : R == Rel::Gt ? x > y
                 : R == Rel::Le ? x <= y
                                : x >= y;
    if (!holds) ok = false;
  }
  return boolean(cx, ok);
}

template <bool (*P)(uint32_t)>
Value char_class(Ctx& cx, const Value* a, int) {
  return boolean(cx, P(as_char(cx, a[0])));
}
bool alphanumeric(uint32_t c) { return is_alpha(c) || is_digit(c); }
bool graphic(uint32_t c) { return c >= 32 && c != 127; }

int64_t radix_arg(Ctx& cx, const Value* a, int n, int at) {
  if (n <= at) return 10;
  int64_t r = as_fixnum(cx, a[at]);
  if (r < 2 || r > 36) type_error(cx, a[at], "a radix between 2 and 36");
  return r;
}
Value digit_char_p_(Ctx& cx, const Value* a, int n) {
  uint32_t c = as_char(cx, a[0]);
  int64_t radix = radix_arg(cx, a, n, 1);
  int64_t w = is_digit(c) ? c - '0' : is_alpha(c) ? downcase(c) - 'a' + 10 : 99;
  return w < radix ? Value::fixnum(w) : Value::nil();
}
Value digit_char_(Ctx& cx, const Value* a, int n) {
  int64_t w = as_fixnum(cx, a[0]);
  int64_t radix = radix_arg(cx, a, n, 1);
  if (w < 0 || w >= radix) return Value::nil();
  return Value::character(static_cast<uint32_t>(w < 10 ? '0' + w : 'A' + w - 10));
}

}  // namespace

void register_strings(Runtime& rt) {
  rt.define_native("string", string_, 1,
                   "A string designator's string: a string, a symbol's name, or a character.");
  rt.define_native("make-string", make_string_, Arity::at_least(1),
                   "(make-string N &key initial-element): a string of N characters.");
  rt.define_native("char", char_, 2, "(char STRING INDEX): the character at INDEX.");
  rt.define_native("schar", char_, 2, "(schar STRING INDEX): the character at INDEX.");
  rt.define_native("%setchar", setchar_, 3,
                   "(setf char): (%setchar STRING INDEX CHARACTER) returns CHARACTER.");
  rt.define_native("string=", string_compare<Rel::Eq, false>, Arity::at_least(2),
                   "True when the strings are equal (:start1 :end1 :start2 :end2).");
  rt.define_native("string/=", string_compare<Rel::Ne, false>, Arity::at_least(2),
                   "The index where the strings differ, or nil when equal.");
  rt.define_native("string<", string_compare<Rel::Lt, false>, Arity::at_least(2),
                   "The mismatch index when STRING1 sorts before STRING2, else nil.");
  rt.define_native("string>", string_compare<Rel::Gt, false>, Arity::at_least(2),
                   "The mismatch index when STRING1 sorts after STRING2, else nil.");
  rt.define_native("string<=", string_compare<Rel::Le, false>, Arity::at_least(2),
                   "The mismatch index when STRING1 does not sort after STRING2, else nil.");
  rt.define_native("string>=", string_compare<Rel::Ge, false>, Arity::at_least(2),
                   "The mismatch index when STRING1 does not sort before STRING2, else nil.");
  rt.define_native("string-equal", string_compare<Rel::Eq, true>, Arity::at_least(2),
                   "Like string=, ignoring case.");
  rt.define_native("string-not-equal", string_compare<Rel::Ne, true>, Arity::at_least(2),
                   "Like string/=, ignoring case.");
  rt.define_native("string-lessp", string_compare<Rel::Lt, true>, Arity::at_least(2),
                   "Like string<, ignoring case.");
  rt.define_native("string-greaterp", string_compare<Rel::Gt, true>, Arity::at_least(2),
                   "Like string>, ignoring case.");
  rt.define_native("string-not-greaterp", string_compare<Rel::Le, true>, Arity::at_least(2),
                   "Like string<=, ignoring case.");
  rt.define_native("string-not-lessp", string_compare<Rel::Ge, true>, Arity::at_least(2),
                   "Like string>=, ignoring case.");
  rt.define_native("string-upcase", change_case<Case::Up>, Arity::at_least(1),
                   "An upper-case copy of a string (:start :end).");
  rt.define_native("string-downcase", change_case<Case::Down>, Arity::at_least(1),
                   "A lower-case copy of a string (:start :end).");
  rt.define_native("string-capitalize", change_case<Case::Capitalize>, Arity::at_least(1),
                   "A copy with each word's first letter upper case and the rest lower case.");
  rt.define_native("string-trim", trim<true, true>, 2,
                   "(string-trim CHAR-BAG STRING): STRING without those characters at its ends.");
  rt.define_native("string-left-trim", trim<true, false>, 2,
                   "(string-left-trim CHAR-BAG STRING): without those characters at the start.");
  rt.define_native("string-right-trim", trim<false, true>, 2,
                   "(string-right-trim CHAR-BAG STRING): without those characters at the end.");
  rt.define_native("char-code", char_code_, 1, "A character's code point.");
  rt.define_native("char-int", char_code_, 1, "A character's code point.");
  rt.define_native("code-char", code_char_, 1, "The character with a code point.");
  rt.define_native("char-upcase", char_upcase_, 1, "The upper-case form of a character.");
  rt.define_native("char-downcase", char_downcase_, 1, "The lower-case form of a character.");
  rt.define_native("char=", char_compare<Rel::Eq, false>, Arity::at_least(1),
                   "True when all characters are the same.");
  rt.define_native("char/=", char_compare<Rel::Ne, false>, Arity::at_least(1),
                   "True when no two characters are the same.");
  rt.define_native("char<", char_compare<Rel::Lt, false>, Arity::at_least(1),
                   "True when the character codes strictly increase.");
  rt.define_native("char>", char_compare<Rel::Gt, false>, Arity::at_least(1),
                   "True when the character codes strictly decrease.");
  rt.define_native("char<=", char_compare<Rel::Le, false>, Arity::at_least(1),
                   "True when the character codes never decrease.");
  rt.define_native("char>=", char_compare<Rel::Ge, false>, Arity::at_least(1),
                   "True when the character codes never increase.");
  rt.define_native("char-equal", char_compare<Rel::Eq, true>, Arity::at_least(1),
                   "Like char=, ignoring case.");
  rt.define_native("char-not-equal", char_compare<Rel::Ne, true>, Arity::at_least(1),
                   "Like char/=, ignoring case.");
  rt.define_native("char-lessp", char_compare<Rel::Lt, true>, Arity::at_least(1),
                   "Like char<, ignoring case.");
  rt.define_native("char-greaterp", char_compare<Rel::Gt, true>, Arity::at_least(1),
                   "Like char>, ignoring case.");
  rt.define_native("alpha-char-p", char_class<is_alpha>, 1, "True for a letter.");
  rt.define_native("alphanumericp", char_class<alphanumeric>, 1, "True for a letter or digit.");
  rt.define_native("upper-case-p", char_class<is_upper>, 1, "True for an upper-case letter.");
  rt.define_native("lower-case-p", char_class<is_lower>, 1, "True for a lower-case letter.");
  rt.define_native("both-case-p", char_class<is_alpha>, 1, "True for a letter that has a case.");
  rt.define_native("graphic-char-p", char_class<graphic>, 1,
                   "True for a printing character (space included).");
  rt.define_native("digit-char-p", digit_char_p_, Arity(1, 2),
                   "The digit's weight in RADIX (default 10), or nil.");
  rt.define_native("digit-char", digit_char_, Arity(1, 2),
                   "The character of digit WEIGHT in RADIX (default 10), or nil.");
}

}  // namespace arplan
