#include "sim/world_reader.hpp"

#include <charconv>
#include <optional>

#include "runtime/errors.hpp"
#include "runtime/reader.hpp"
#include "sim/world_file.hpp"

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

// The reader nests without bound; the conversion recurses, so it stops well before the stack.
constexpr int kMaxDepth = 64;

class Converter {
 public:
  Converter(Runtime& rt, const std::string& file) : rt_(rt), file_(file) {}

  // `cell` is the cons whose car is `v` (null at top level); the reader gives each cell the
  // position of its element, and each list the position of its opener.
  Datum convert(Value v, Value cell, int depth) {
    Datum d;
    if (const SourcePos* p = rt_.position_of(v.is_cons() ? v : cell)) {
      d.line = static_cast<int>(p->line);
      d.col = static_cast<int>(p->col);
    }
    if (depth > kMaxDepth) fail(d, "nested too deeply for a world file");
    if (v.is_nil() || v.is_cons()) {
      d.kind = Datum::Kind::List;
      Value rest = v;
      for (; rest.is_cons(); rest = rest.as<Cons>()->cdr)
        d.items.push_back(convert(rest.as<Cons>()->car, rest, depth + 1));
      if (!rest.is_nil()) fail(d, "a dotted list has no meaning in a world file");
    } else if (v.is_fixnum()) {
      d.kind = Datum::Kind::Number;
      d.number = static_cast<double>(v.as_fixnum());
    } else if (v.is(Type::Float)) {
      d.kind = Datum::Kind::Number;
      d.number = v.as<Float>()->value;
    } else if (v.is(Type::Symbol)) {
      const Symbol* s = v.as<Symbol>();
      d.kind = Datum::Kind::Symbol;
      d.text = s->is_keyword() ? ":" + s->name : s->name;
    } else if (v.is(Type::String)) {
      d.kind = Datum::Kind::String;
      d.text = v.as<String>()->data;
    } else {
      fail(d, "expected a list, symbol, number or string");
    }
    return d;
  }

  [[noreturn]] void fail(const Datum& d, const std::string& message) const {
    throw WorldFileError(file_, d.line, d.col, message);
  }

 private:
  Runtime& rt_;
  const std::string& file_;
};

// The reader's messages read "FILE:LINE:COL: what"; split them back into their parts.
[[noreturn]] void rethrow_syntax_error(const std::string& file, const std::string& message) {
  int line = 0, col = 0;
  std::string_view rest(message);
  if (rest.substr(0, file.size() + 1) == file + ":") {
    rest.remove_prefix(file.size() + 1);
    auto [p1, e1] = std::from_chars(rest.data(), rest.data() + rest.size(), line);
    if (e1 == std::errc() && p1 < rest.data() + rest.size() && *p1 == ':') {
      auto [p2, e2] = std::from_chars(p1 + 1, rest.data() + rest.size(), col);
      if (e2 == std::errc() && p2 + 1 < rest.data() + rest.size() && p2[0] == ':')
        rest = std::string_view(p2 + 2, rest.data() + rest.size() - (p2 + 2));
    }
  }
  throw WorldFileError(file, line, col, std::string(rest));
}

}  // namespace

std::vector<Datum> read_datums(std::string_view text, const std::string& file) {
  Runtime rt;  // a private one: reading shares nothing with any other world or interpreter
  Ctx& cx = rt.main();
  std::vector<Datum> out;
  try {
    Reader reader(cx, text, file);
    Converter converter(rt, file);
    while (std::optional<Value> form = reader.read())
      out.push_back(converter.convert(*form, Value::nil(), 0));
  } catch (const LispThrow& e) {
    rethrow_syntax_error(file, condition_message(cx, e.condition.get()));
  }
  return out;
}

}  // namespace arplan::sim
