// How each kind of value prints. Escaped output is meant to read back: symbols whose names
// would read as something else get | |, strings get quotes, characters get #\ names.
#include "runtime/printer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "runtime/errors.hpp"
#include "runtime/reader.hpp"

namespace arplan {

namespace {

struct CharName {
  uint32_t code;
  const char* name;
};
constexpr CharName kCharNames[] = {
    {32, "Space"},    {10, "Newline"}, {9, "Tab"},   {13, "Return"}, {0, "Nul"},
    {8, "Backspace"}, {127, "Rubout"}, {12, "Page"}, {27, "Escape"}, {7, "Bell"},
};

bool needs_bars(std::string_view name) {
  if (name.empty() || name[0] == '#' || name[0] == ':') return true;
  for (char c : name)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == '(' ||
        c == ')' || c == '\'' || c == '`' || c == ',' || c == '"' || c == ';' || c == '|' ||
        c == '\\')
      return true;
  return token_is_number(name) || name.find_first_not_of('.') == std::string_view::npos;
}

void put_symbol_name(std::string& out, std::string_view name, bool escape) {
  if (!escape || !needs_bars(name)) {
    out += name;
    return;
  }
  out += '|';
  for (char c : name) {
    if (c == '|' || c == '\\') out += '\\';
    out += c;
  }
  out += '|';
}

const char* test_name(HashTest t) {
  switch (t) {
    case HashTest::Eq:
      return "eq";
    case HashTest::Eql:
      return "eql";
    case HashTest::Equal:
      return "equal";
    case HashTest::Equalp:
      return "equalp";
  }
  return "?";
}

class Printer {
 public:
  Printer(Ctx& cx, std::string& out, bool escape) : cx_(cx), out_(out), escape_(escape) {}

  // Car-direction nesting is bounded, so a structure circular through its cars (or absurdly
  // deep) is an error rather than an ever-growing string.
  void print(Value v) {
    constexpr size_t kMaxDepth = 200000;
    if (depth_ >= kMaxDepth)
      signal_error(cx_, cx_.rt.sym.error,
                   "print: structure nested deeper than 200000 levels (is it circular?)");
    ++depth_;
    print_one(v);
    --depth_;
  }

  void print_one(Value v) {
    cx_.check_c_stack();
    if (v.is_cons()) {
      print_list(v);
    } else if (v.is_nil()) {
      out_ += "nil";
    } else if (v.is_fixnum()) {
      char buf[24];
      auto r = std::to_chars(buf, buf + sizeof buf, v.as_fixnum());
      out_.append(buf, r.ptr);
    } else if (v.is_char()) {
      print_char(v.as_char());
    } else if (v.is_object()) {
      print_object(v);
    } else {
      out_ += v.is_unbound() ? "#<unbound>" : "#<marker>";
    }
  }

 private:
  // (quote x) as 'x and friends, but only for exactly two-element proper lists.
  const char* prefix_of(Value list) {
    Value head = car(list), rest = cdr(list);
    if (!head.is(Type::Symbol) || !rest.is_cons() || !cdr(rest).is_nil()) return nullptr;
    const Symbols& s = cx_.rt.sym;
    Symbol* sym = head.as<Symbol>();
    if (sym == s.quote) return "'";
    if (sym == s.function) return "#'";
    if (sym == s.quasiquote) return "`";
    if (sym == s.unquote) return ",";
    if (sym == s.unquote_splicing) return ",@";
    return nullptr;
  }

  void print_list(Value v) {
    if (const char* prefix = prefix_of(v)) {
      out_ += prefix;
      print(car(cdr(v)));
      return;
    }
    out_ += '(';
    // Brent's cycle detection along the cdrs: a circular list prints a finite prefix and
    // " ..." instead of running out of memory.
    Value saved = v;
    size_t steps = 0, power = 1;
    bool first = true;
    while (v.is_cons()) {
      if (!first) out_ += ' ';
      first = false;
      print(car(v));
      v = cdr(v);
      if (v == saved) {
        out_ += " ...)";
        return;
      }
      if (++steps == power) {
        saved = v;
        power *= 2;
        steps = 0;
      }
    }
    if (!v.is_nil()) {
      out_ += " . ";
      print(v);
    }
    out_ += ')';
  }

  void print_char(uint32_t code) {
    if (!escape_) {
      put_character(out_, code);
      return;
    }
    out_ += "#\\";
    for (const CharName& n : kCharNames)
      if (n.code == code) {
        out_ += n.name;
        return;
      }
    if (code > 32 && code < 127) {
      out_ += static_cast<char>(code);
      return;
    }
    char buf[16];
    std::snprintf(buf, sizeof buf, "U+%04X", code);
    out_ += buf;
  }

  void print_string(const std::string& s) {
    if (!escape_) {
      out_ += s;
      return;
    }
    out_ += '"';
    for (char c : s) {
      if (c == '"' || c == '\\') out_ += '\\';
      out_ += c;
    }
    out_ += '"';
  }

  // #S(point :x 1 :y 2), slot names from the type's %struct-slots property (set by defstruct).
  // A type whose %print-function property is a function prints as the string it returns
  // instead; like a condition's report, it may run Lisp, with the caller's root keeping the
  // structure alive.
  void print_structure(Value v) {
    const Vector* s = v.as<Vector>();
    Value names, printer;
    if (s->items[0].is(Type::Symbol))
      for (Value p = s->items[0].as<Symbol>()->plist; p.is_cons() && cdr(p).is_cons();
           p = cdr(cdr(p))) {
        if (symbol_name(car(p)) == "%struct-slots") names = car(cdr(p));
        if (symbol_name(car(p)) == "%print-function") printer = car(cdr(p));
      }
    if (is_function(printer)) {
      Value text = cx_.call(printer, {v});
      if (text.is(Type::String)) {
        out_ += text.as<String>()->data;
        return;
      }
    }
    out_ += "#S(";
    print(s->items[0]);
    for (size_t i = 1; i < s->items.size(); ++i) {
      out_ += ' ';
      if (names.is_cons()) {
        out_ += ':';
        put_symbol_name(out_, symbol_name(car(names)), escape_);
        names = cdr(names);
        out_ += ' ';
      }
      print(s->items[i]);
    }
    out_ += ')';
  }

  void print_symbol(const Symbol* s) {
    if (s->is_keyword()) {
      out_ += ':';
    } else if (escape_ && !(s->flags & Symbol::kInterned)) {
      out_ += "#:";
    }
    put_symbol_name(out_, s->name, escape_);
  }

  void print_name(Value name) {
    if (name.is(Type::Symbol))
      put_symbol_name(out_, name.as<Symbol>()->name, true);
    else
      print(name);
  }

  void print_object(Value v) {
    Object* o = v.as_object();
    switch (o->type) {
      case Type::Symbol:
        print_symbol(v.as<Symbol>());
        break;
      case Type::String:
        print_string(v.as<String>()->data);
        break;
      case Type::Float:
        print_float(out_, v.as<Float>()->value);
        break;
      case Type::Vector: {
        if (v.as<Vector>()->is_structure()) {
          print_structure(v);
          break;
        }
        out_ += "#(";
        const std::vector<Value>& items = v.as<Vector>()->items;
        for (size_t i = 0; i < items.size(); i++) {
          if (i) out_ += ' ';
          print(items[i]);
        }
        out_ += ')';
        break;
      }
      case Type::HashTable: {
        const HashTable* h = v.as<HashTable>();
        out_ += "#<hash-table :test ";
        out_ += test_name(h->test);
        out_ += " :count " + std::to_string(h->live) + ">";
        break;
      }
      case Type::Closure: {
        Value name = v.as<Closure>()->code->name;
        out_ += "#<function ";
        if (name.is_nil())
          out_ += "(lambda)";
        else
          print_name(name);
        out_ += '>';
        break;
      }
      case Type::Native:
        out_ += "#<native ";
        print_name(v.as<Native>()->name);
        out_ += '>';
        break;
      case Type::Condition:
        print_condition(v);
        break;
      case Type::Stream:
        out_ += "#<stream>";
        break;
      case Type::Foreign:
        out_ += "#<";
        out_ += v.as<Foreign>()->cls->name;
        out_ += '>';
        break;
      case Type::Code:
        out_ += "#<code>";
        break;
      case Type::Box:
        out_ += "#<box>";
        break;
      case Type::Cons:
        print_list(v);
        break;
      case Type::Free:
        out_ += "#<free>";
        break;
    }
  }

  void print_condition(Value v) {
    // condition_message may run Lisp (a report function), so nothing of ours may be held
    // unrooted across it; the caller's root keeps v and everything it reaches alive.
    std::string message = condition_message(cx_, v);
    if (!escape_) {
      out_ += message;
      return;
    }
    out_ += "#<";
    print_name(v.as<Condition>()->kind);
    out_ += ' ';
    print_string(message);
    out_ += '>';
  }

  Ctx& cx_;
  std::string& out_;
  size_t depth_ = 0;
  bool escape_;
};

}  // namespace

void put_character(std::string& out, uint32_t code) {
  if (code < 0x100) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

void print_float(std::string& out, double d) {
  if (std::isnan(d)) {
    out += "#<nan>";
    return;
  }
  if (std::isinf(d)) {
    out += d < 0 ? "#<-inf>" : "#<inf>";
    return;
  }
  // The shortest round-trip digits, then laid out as CL does: plain decimals for magnitudes
  // in [1e-3, 1e7), scientific notation outside.
  char buf[40];
  auto r = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::scientific);
  std::string_view sci(buf, static_cast<size_t>(r.ptr - buf));
  if (sci[0] == '-') {
    out += '-';
    sci.remove_prefix(1);
  }
  size_t e = sci.find('e');
  std::string digits;
  for (char c : sci.substr(0, e))
    if (c != '.') digits += c;
  int exponent = std::atoi(std::string(sci.substr(e + 1)).c_str());
  if (d == 0 || (exponent >= -3 && exponent < 7)) {
    if (exponent < 0) {
      out += "0.";
      out.append(static_cast<size_t>(-exponent - 1), '0');
      out += digits;
    } else {
      size_t int_len = static_cast<size_t>(exponent) + 1;
      if (digits.size() <= int_len) {
        out += digits;
        out.append(int_len - digits.size(), '0');
        out += ".0";
      } else {
        out.append(digits, 0, int_len);
        out += '.';
        out.append(digits, int_len);
      }
    }
    return;
  }
  out += digits[0];
  out += '.';
  out += digits.size() > 1 ? digits.substr(1) : "0";
  out += 'e';
  out += std::to_string(exponent);
}

void print_value(Ctx& cx, std::string& out, Value v, bool escape) {
  StackMark mark(cx);
  cx.push(v);
  Printer(cx, out, escape).print(v);
}

std::string print_to_string(Ctx& cx, Value v, bool escape) {
  std::string out;
  print_value(cx, out, v, escape);
  return out;
}

}  // namespace arplan
