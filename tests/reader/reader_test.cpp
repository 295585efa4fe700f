// The reader: every syntax it accepts, the positions it records, and the errors it signals
// (FILE:LINE:COL first, reader-error versus end-of-file), including the 100,000-deep case.
#include "runtime/reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "embedding/interpreter.hpp"
#include "runtime/errors.hpp"
#include "runtime/printer.hpp"

namespace arplan {
namespace {

class ReaderTest : public ::testing::Test {
 protected:
  Interpreter lisp;
  Runtime& rt = lisp.runtime();
  Ctx& cx = rt.main();

  Value read1(std::string_view text, std::string_view file = "test.rpl") {
    Reader r(cx, text, file);
    std::optional<Value> v = r.read();
    EXPECT_TRUE(v.has_value()) << text;
    return v ? *v : Value::nil();
  }
  std::string reprint(std::string_view text) { return print_to_string(cx, read1(text)); }

  struct Failure {
    std::string type, message;
  };
  // The condition type and message of the Lisp error `fn` signals.
  Failure failure(const std::function<void()>& fn) {
    try {
      fn();
    } catch (const LispThrow& t) {
      Value c = t.condition.get();
      return {std::string(symbol_name(c.as<Condition>()->kind)), condition_message(cx, c)};
    }
    ADD_FAILURE() << "no error signalled";
    return {};
  }
  Failure read_failure(std::string_view text) {
    return failure([&] {
      Reader r(cx, text, "f.rpl");
      while (r.read()) {
      }
    });
  }
  Value sym(std::string_view name) { return Value::object(rt.intern(name)); }
};

TEST_F(ReaderTest, Integers) {
  EXPECT_EQ(read1("42"), Value::fixnum(42));
  EXPECT_EQ(read1("-7"), Value::fixnum(-7));
  EXPECT_EQ(read1("+5"), Value::fixnum(5));
  EXPECT_EQ(read1("0"), Value::fixnum(0));
  EXPECT_EQ(read1("12."), Value::fixnum(12));  // CL: a trailing dot means decimal
  EXPECT_EQ(read1("2305843009213693951"), Value::fixnum(kFixnumMax));
  EXPECT_EQ(read1("-2305843009213693952"), Value::fixnum(kFixnumMin));
}

TEST_F(ReaderTest, TooLargeIntegersAreReaderErrors) {
  for (const char* text :
       {"2305843009213693952", "-2305843009213693953", "99999999999999999999999999999"}) {
    Failure f = read_failure(text);
    EXPECT_EQ(f.type, "reader-error") << text;
    EXPECT_EQ(f.message.rfind("f.rpl:1:1: integer too large", 0), 0u) << f.message;
  }
}

TEST_F(ReaderTest, RadixIntegers) {
  EXPECT_EQ(read1("#x1F"), Value::fixnum(31));
  EXPECT_EQ(read1("#XfF"), Value::fixnum(255));
  EXPECT_EQ(read1("#b-101"), Value::fixnum(-5));
  EXPECT_EQ(read1("#o17"), Value::fixnum(15));
  EXPECT_EQ(read1("#36rZ"), Value::fixnum(35));
  EXPECT_EQ(read_failure("#b102").type, "reader-error");
  EXPECT_EQ(read_failure("#1r0").type, "reader-error");
}

TEST_F(ReaderTest, Floats) {
  struct Case {
    const char* text;
    double value;
  };
  for (Case c : {Case{"1.5", 1.5}, Case{"-0.5", -0.5}, Case{"1e10", 1e10}, Case{"1.5e-3", 1.5e-3},
                 Case{".5", 0.5}, Case{"1.0d0", 1.0}, Case{"-.25", -0.25}, Case{"1.e2", 100.0},
                 Case{"2E3", 2000.0}, Case{"+3.0f1", 30.0}}) {
    Value v = read1(c.text);
    ASSERT_TRUE(v.is(Type::Float)) << c.text;
    EXPECT_EQ(v.as<Float>()->value, c.value) << c.text;
  }
  Value z = read1("-0.0");
  EXPECT_TRUE(std::signbit(z.as<Float>()->value));
  EXPECT_EQ(read_failure("1e400").type, "reader-error");
}

TEST_F(ReaderTest, PotentialNumbersThatAreSymbols) {
  for (const char* text : {"1+", "1-", "+", "-", "a1", "1a", "e5", ".e5", "--1", "1.5.2"}) {
    Value v = read1(text);
    ASSERT_TRUE(v.is(Type::Symbol)) << text;
    EXPECT_EQ(v.as<Symbol>()->name, text);
  }
  EXPECT_EQ(read_failure("1/2").type, "reader-error");
  EXPECT_EQ(read_failure("...").type, "reader-error");
}

TEST_F(ReaderTest, SymbolsKeepCaseAndEscapes) {
  EXPECT_EQ(read1("Foo"), sym("Foo"));
  EXPECT_NE(read1("Foo"), read1("foo"));
  EXPECT_EQ(read1("|a b|"), sym("a b"));
  EXPECT_EQ(read1("a\\ b"), sym("a b"));
  EXPECT_EQ(read1("|a\\|b|"), sym("a|b"));
  EXPECT_EQ(read1("|42|"), sym("42"));
  EXPECT_EQ(read1("ab|cd|ef"), sym("abcdef"));
  EXPECT_EQ(read1("foo:bar"), sym("foo:bar"));
  EXPECT_EQ(read1("a#b"), sym("a#b"));
}

TEST_F(ReaderTest, NilTAndKeywords) {
  EXPECT_TRUE(read1("nil").is_nil());
  EXPECT_TRUE(read1("()").is_nil());
  EXPECT_TRUE(read1("( )").is_nil());
  EXPECT_EQ(read1("t"), Value::object(rt.sym.t));
  Value k = read1(":foo");
  ASSERT_TRUE(k.is(Type::Symbol));
  EXPECT_TRUE(k.as<Symbol>()->is_keyword());
  EXPECT_EQ(k, rt.keyword("foo"));
  EXPECT_EQ(read1(":|a b|"), rt.keyword("a b"));
  EXPECT_EQ(read_failure(": ").type, "reader-error");
}

TEST_F(ReaderTest, UninternedSymbolsAreFresh) {
  Value a = read1("#:g"), b = read1("#:g");
  ASSERT_TRUE(a.is(Type::Symbol));
  EXPECT_EQ(a.as<Symbol>()->name, "g");
  EXPECT_NE(a, b);
  EXPECT_NE(a, sym("g"));
}

TEST_F(ReaderTest, Strings) {
  Value s = read1(R"("a \"q\" \\ b")");
  ASSERT_TRUE(s.is(Type::String));
  EXPECT_EQ(s.as<String>()->data, "a \"q\" \\ b");
  EXPECT_EQ(read1("\"line1\nline2\"").as<String>()->data, "line1\nline2");
  EXPECT_EQ(read1(R"("\n")").as<String>()->data, "n");  // CL: backslash quotes any char
  EXPECT_EQ(read1("\"\"").as<String>()->data, "");
  EXPECT_EQ(read1("\"h\xC3\xA9\"").as<String>()->data, "h\xC3\xA9");
}

TEST_F(ReaderTest, Characters) {
  struct Case {
    const char* text;
    uint32_t code;
  };
  for (Case c :
       {Case{"#\\a", 'a'}, Case{"#\\A", 'A'}, Case{"#\\space", ' '}, Case{"#\\Space", ' '},
        Case{"#\\newline", '\n'}, Case{"#\\Tab", '\t'}, Case{"#\\return", '\r'}, Case{"#\\nul", 0},
        Case{"#\\(", '('}, Case{"#\\)", ')'}, Case{"#\\;", ';'}, Case{"#\\\"", '"'},
        Case{"#\\ ", ' '}, Case{"#\\\\", '\\'}, Case{"#\\U+20AC", 0x20AC},
        Case{"#\\\xE2\x82\xAC", 0x20AC}, Case{"#\\1", '1'}, Case{"#\\Rubout", 127}}) {
    Value v = read1(c.text);
    ASSERT_TRUE(v.is_char()) << c.text;
    EXPECT_EQ(v.as_char(), c.code) << c.text;
  }
  Value list = read1("(#\\a #\\b)");
  EXPECT_EQ(list_length(cx, list), 2u);
  Failure f = read_failure("  #\\bogus");
  EXPECT_EQ(f.type, "reader-error");
  EXPECT_EQ(f.message, "f.rpl:1:3: unknown character name #\\bogus");
}

TEST_F(ReaderTest, ListsAndDottedPairs) {
  EXPECT_EQ(reprint("(1 2 3)"), "(1 2 3)");
  EXPECT_EQ(reprint("(1 . 2)"), "(1 . 2)");
  EXPECT_EQ(reprint("(1 2 . 3)"), "(1 2 . 3)");
  EXPECT_EQ(reprint("(1 . (2 3))"), "(1 2 3)");
  EXPECT_EQ(reprint("((a b) (c (d)) ())"), "((a b) (c (d)) nil)");
  EXPECT_EQ(reprint("(a .b)"), "(a .b)");  // ".b" is a symbol, not a dot
  EXPECT_EQ(reprint("(a|.|b)"), "(a.b)");
  Value pair = read1("(x . y)");
  EXPECT_EQ(car(pair), sym("x"));
  EXPECT_EQ(cdr(pair), sym("y"));
}

TEST_F(ReaderTest, DotErrors) {
  for (const char* text : {"(. a)", "(a . b c)", "(a . )", ". a", "(a . . b)", "#(1 . 2)"})
    EXPECT_EQ(read_failure(text).type, "reader-error") << text;
}

TEST_F(ReaderTest, QuoteLikePrefixes) {
  Value q = read1("'x");
  EXPECT_EQ(car(q), Value::object(rt.sym.quote));
  EXPECT_EQ(car(cdr(q)), sym("x"));
  EXPECT_TRUE(cdr(cdr(q)).is_nil());
  EXPECT_EQ(car(read1("#'f")), Value::object(rt.sym.function));
  EXPECT_EQ(car(read1("`(a ,b ,@c)")), Value::object(rt.sym.quasiquote));
  Value inner = car(cdr(read1("`(a ,b ,@c)")));
  EXPECT_EQ(car(car(cdr(inner))), Value::object(rt.sym.unquote));
  EXPECT_EQ(car(car(cdr(cdr(inner)))), Value::object(rt.sym.unquote_splicing));
  EXPECT_EQ(reprint("''a"), "''a");
  EXPECT_EQ(reprint("' a"), "'a");
  EXPECT_EQ(reprint("(quote a b)"), "(quote a b)");
  EXPECT_EQ(read_failure("(a ')").type, "reader-error");
}

TEST_F(ReaderTest, Vectors) {
  Value v = read1("#(1 \"two\" (3) #(4))");
  ASSERT_TRUE(v.is(Type::Vector));
  const auto& items = v.as<Vector>()->items;
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0], Value::fixnum(1));
  EXPECT_TRUE(items[2].is_cons());
  EXPECT_TRUE(items[3].is(Type::Vector));
  EXPECT_EQ(read1("#()").as<Vector>()->items.size(), 0u);
  EXPECT_EQ(reprint("(#(a) #(b (c)))"), "(#(a) #(b (c)))");
}

TEST_F(ReaderTest, Comments) {
  EXPECT_EQ(reprint("; a comment\n(1 ; inside\n 2)"), "(1 2)");
  EXPECT_EQ(reprint("#| block |# 3"), "3");
  EXPECT_EQ(reprint("#| outer #| inner |# still outer |# (a #|x|# b)"), "(a b)");
  EXPECT_EQ(reprint("(a;comment\nb)"), "(a b)");
  Reader r(cx, "  ; only a comment\n #| and a block |#  ", "f.rpl");
  EXPECT_FALSE(r.read().has_value());
}

TEST_F(ReaderTest, SequentialReadsAndOffsets) {
  std::string text = "abc def (x y) \"s\"";
  Reader r(cx, text, "f.rpl");
  EXPECT_EQ(*r.read(), sym("abc"));
  EXPECT_EQ(r.offset(), 4u);  // the space that ended the symbol is consumed, as in CL
  EXPECT_EQ(*r.read(), sym("def"));
  EXPECT_EQ(print_to_string(cx, *r.read()), "(x y)");
  EXPECT_EQ(r.offset(), 13u);
  EXPECT_EQ(r.read()->as<String>()->data, "s");
  EXPECT_FALSE(r.read().has_value());
  size_t end = 0;
  EXPECT_EQ(read_from_string(cx, text, 4, &end), sym("def"));
  EXPECT_EQ(end, 8u);
  EXPECT_EQ(failure([&] { read_from_string(cx, "   ", 0, nullptr); }).type, "end-of-file");
}

TEST_F(ReaderTest, PositionsOfListsAndPrefixes) {
  Reader r(cx, "(a\n  (b c)\n  'd)", "pos.rpl");
  Value form = *r.read();
  const SourcePos* outer = rt.position_of(form);
  ASSERT_NE(outer, nullptr);
  EXPECT_EQ(to_string(*outer), "pos.rpl:1:1");
  const SourcePos* tail = rt.position_of(cdr(form));  // a later cell: its element's position
  ASSERT_NE(tail, nullptr);
  EXPECT_EQ(to_string(*tail), "pos.rpl:2:3");
  const SourcePos* last = rt.position_of(cdr(cdr(form)));
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(to_string(*last), "pos.rpl:3:3");
  Reader atoms(cx, "(x  yy\n 42)", "atoms.rpl");
  Value atom_list = *atoms.read();
  EXPECT_EQ(to_string(*rt.position_of(cdr(atom_list))), "atoms.rpl:1:5");
  EXPECT_EQ(to_string(*rt.position_of(cdr(cdr(atom_list)))), "atoms.rpl:2:2");
  const SourcePos* inner = rt.position_of(car(cdr(form)));
  ASSERT_NE(inner, nullptr);
  EXPECT_EQ(to_string(*inner), "pos.rpl:2:3");
  const SourcePos* quote = rt.position_of(car(cdr(cdr(form))));
  ASSERT_NE(quote, nullptr);
  EXPECT_EQ(to_string(*quote), "pos.rpl:3:3");
}

TEST_F(ReaderTest, ColumnsCountCharactersNotBytes) {
  Reader r(cx, "\"\xC3\xA9\xC3\xA9\" (x)", "u.rpl");
  r.read();
  Value list = *r.read();
  EXPECT_EQ(to_string(*rt.position_of(list)), "u.rpl:1:6");
}

TEST_F(ReaderTest, ErrorsStartWithFileLineColumn) {
  Failure f = read_failure("(a b)\n  (c))");
  EXPECT_EQ(f.type, "reader-error");
  EXPECT_EQ(f.message, "f.rpl:2:6: unexpected ')'");
  f = read_failure("\n\n   #+sbcl 1");
  EXPECT_EQ(f.type, "reader-error");
  EXPECT_EQ(f.message.rfind("f.rpl:3:4: ", 0), 0u) << f.message;
  EXPECT_NE(f.message.find("unsupported"), std::string::npos);
  EXPECT_EQ(read_failure("#-foo x").type, "reader-error");
  EXPECT_EQ(read_failure("#.(+ 1 2)").type, "reader-error");
  EXPECT_EQ(read_failure("#<foo>").type, "reader-error");
}

TEST_F(ReaderTest, UnterminatedFormsSignalEndOfFileAtTheOpener) {
  struct Case {
    const char* text;
    const char* prefix;
  };
  for (Case c :
       {Case{"(a b", "f.rpl:1:1: "}, Case{"(a\n  (b c)\n  (d", "f.rpl:3:3: "},
        Case{"x \"abc", "f.rpl:1:3: "}, Case{" #| never closed", "f.rpl:1:2: "},
        Case{"'", "f.rpl:1:1: "}, Case{"#(1 2", "f.rpl:1:1: "}, Case{"(a |sym", "f.rpl:1:4: "},
        Case{"#\\", "f.rpl:1:1: "}, Case{"#", "f.rpl:1:1: "}}) {
    Failure f = read_failure(c.text);
    EXPECT_EQ(f.type, "end-of-file") << c.text;
    EXPECT_EQ(f.message.rfind(c.prefix, 0), 0u) << c.text << " -> " << f.message;
  }
}

TEST_F(ReaderTest, HundredThousandNestedParentheses) {
  constexpr size_t kDepth = 100'000;
  std::string text(kDepth, '(');
  text += "x";
  text.append(kDepth, ')');
  Value v = read1(text);
  size_t depth = 0;
  while (v.is_cons()) {
    v = car(v);
    depth++;
  }
  EXPECT_EQ(depth, kDepth);
  EXPECT_EQ(v, sym("x"));
  // Unbalanced the other way: a clean end-of-file, not a crash.
  EXPECT_EQ(read_failure(std::string(kDepth, '(')).type, "end-of-file");
  EXPECT_EQ(read_failure(std::string(kDepth, '\'')).type, "end-of-file");
  EXPECT_EQ(read_failure(std::string(kDepth, ')')).type, "reader-error");
}

TEST_F(ReaderTest, MillionElementList) {
  std::string text = "(";
  for (int i = 0; i < 1'000'000; i++) text += std::to_string(i % 1000) + " ";
  text += ")";
  Value v = read1(text);
  EXPECT_EQ(list_length(cx, v), 1'000'000u);
}

TEST_F(ReaderTest, EvalSourceReportsReaderPositions) {
  try {
    lisp.eval("(+ 1 2)\n(car '(a b)))", "bad.rpl");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.condition_type(), "reader-error");
    EXPECT_NE(std::string(e.what()).find("bad.rpl:2:13: unexpected ')'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace arplan
