// The printer: how each kind of value prints in prin1 and princ style, that what it prints
// reads back as the same value, and that long, deep and circular structures print safely.
#include "runtime/printer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "embedding/interpreter.hpp"
#include "runtime/errors.hpp"
#include "runtime/fiber.hpp"
#include "runtime/reader.hpp"

namespace arplan {
namespace {

class PrinterTest : public ::testing::Test {
 protected:
  Interpreter lisp;
  Runtime& rt = lisp.runtime();
  Ctx& cx = rt.main();

  Value read1(std::string_view text) {
    Reader r(cx, text, "t.rpl");
    std::optional<Value> v = r.read();
    EXPECT_TRUE(v.has_value()) << text;
    return v ? *v : Value::nil();
  }
  std::string prin1(Value v) { return print_to_string(cx, v, true); }
  std::string princ(Value v) { return print_to_string(cx, v, false); }
  std::string float_text(double d) {
    std::string out;
    print_float(out, d);
    return out;
  }
  std::string eval_print(std::string_view code) { return lisp.print(lisp.eval(code)); }
};

TEST_F(PrinterTest, Immediates) {
  EXPECT_EQ(prin1(Value::nil()), "nil");
  EXPECT_EQ(prin1(Value::object(rt.sym.t)), "t");
  EXPECT_EQ(prin1(Value::fixnum(42)), "42");
  EXPECT_EQ(prin1(Value::fixnum(-7)), "-7");
  EXPECT_EQ(prin1(Value::fixnum(kFixnumMin)), "-2305843009213693952");
}

TEST_F(PrinterTest, FloatsAreShortestAndAlwaysLookLikeFloats) {
  EXPECT_EQ(float_text(1.0), "1.0");
  EXPECT_EQ(float_text(0.1), "0.1");
  EXPECT_EQ(float_text(1.5e20), "1.5e20");
  EXPECT_EQ(float_text(-0.0), "-0.0");
  EXPECT_EQ(float_text(0.0), "0.0");
  EXPECT_EQ(float_text(3.14159), "3.14159");
  EXPECT_EQ(float_text(123456.0), "123456.0");
  EXPECT_EQ(float_text(1e7), "1.0e7");
  EXPECT_EQ(float_text(0.001), "0.001");
  EXPECT_EQ(float_text(1e-4), "1.0e-4");
  EXPECT_EQ(float_text(-2.5e-10), "-2.5e-10");
  EXPECT_EQ(float_text(1.0 / 3), "0.3333333333333333");
  EXPECT_EQ(float_text(std::nan("")), "#<nan>");
  EXPECT_EQ(float_text(HUGE_VAL), "#<inf>");
  EXPECT_EQ(float_text(-HUGE_VAL), "#<-inf>");
  EXPECT_EQ(prin1(rt.make_float(2.5)), "2.5");
}

TEST_F(PrinterTest, RandomFloatsRoundTripBitForBit) {
  std::mt19937_64 gen(12345);
  for (int i = 0; i < 20000; i++) {
    uint64_t bits = gen();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    if (!std::isfinite(d)) continue;
    std::string text = float_text(d);
    Value back = read1(text);
    ASSERT_TRUE(back.is(Type::Float)) << text;
    double e = back.as<Float>()->value;
    ASSERT_EQ(std::memcmp(&d, &e, sizeof d), 0) << text;
  }
}

TEST_F(PrinterTest, StringsAndCharacters) {
  Value s = rt.make_string("say \"hi\" \\o/");
  EXPECT_EQ(prin1(s), R"("say \"hi\" \\o/")");
  EXPECT_EQ(princ(s), R"(say "hi" \o/)");
  EXPECT_EQ(prin1(Value::character('a')), "#\\a");
  EXPECT_EQ(prin1(Value::character(' ')), "#\\Space");
  EXPECT_EQ(prin1(Value::character('\n')), "#\\Newline");
  EXPECT_EQ(prin1(Value::character('\t')), "#\\Tab");
  EXPECT_EQ(prin1(Value::character(0)), "#\\Nul");
  EXPECT_EQ(prin1(Value::character('(')), "#\\(");
  EXPECT_EQ(prin1(Value::character(1)), "#\\U+0001");
  EXPECT_EQ(prin1(Value::character(0x20AC)), "#\\U+20AC");
  EXPECT_EQ(princ(Value::character('a')), "a");
  EXPECT_EQ(princ(Value::character(0x20AC)), "\xE2\x82\xAC");
}

TEST_F(PrinterTest, Symbols) {
  EXPECT_EQ(prin1(Value::object(rt.intern("foo-bar"))), "foo-bar");
  EXPECT_EQ(prin1(Value::object(rt.intern("CamelCase"))), "CamelCase");
  EXPECT_EQ(prin1(rt.keyword("key")), ":key");
  EXPECT_EQ(princ(rt.keyword("key")), ":key");
  EXPECT_EQ(prin1(rt.make_symbol("g12")), "#:g12");
  EXPECT_EQ(princ(rt.make_symbol("g12")), "g12");
  EXPECT_EQ(prin1(Value::object(rt.intern("a b"))), "|a b|");
  EXPECT_EQ(princ(Value::object(rt.intern("a b"))), "a b");
  EXPECT_EQ(prin1(Value::object(rt.intern("42"))), "|42|");
  EXPECT_EQ(prin1(Value::object(rt.intern("1.5"))), "|1.5|");
  EXPECT_EQ(prin1(Value::object(rt.intern("a|b"))), "|a\\|b|");
  EXPECT_EQ(prin1(Value::object(rt.intern(""))), "||");
  EXPECT_EQ(prin1(Value::object(rt.intern("1+"))), "1+");
  EXPECT_EQ(prin1(Value::object(rt.intern("#x"))), "|#x|");
}

TEST_F(PrinterTest, ListsAndAbbreviations) {
  EXPECT_EQ(prin1(read1("(1 (2 3) . 4)")), "(1 (2 3) . 4)");
  EXPECT_EQ(prin1(read1("(quote x)")), "'x");
  EXPECT_EQ(prin1(read1("(function f)")), "#'f");
  EXPECT_EQ(prin1(read1("`(a ,b ,@c)")), "`(a ,b ,@c)");
  EXPECT_EQ(prin1(read1("(quote)")), "(quote)");
  EXPECT_EQ(prin1(read1("(quote . x)")), "(quote . x)");
  EXPECT_EQ(prin1(read1("(a \"s\" #\\c)")), "(a \"s\" #\\c)");
  EXPECT_EQ(princ(read1("(a \"s\" #\\c)")), "(a s c)");
}

TEST_F(PrinterTest, VectorsAndHashTables) {
  EXPECT_EQ(prin1(read1("#(1 #(2) \"x\")")), "#(1 #(2) \"x\")");
  EXPECT_EQ(prin1(rt.make_vector(0)), "#()");
  EXPECT_EQ(eval_print("(let ((h (make-hash-table :test 'equal)))"
                       " (setf (gethash 1 h) 2 (gethash 2 h) 3 (gethash 3 h) 4) h)"),
            "#<hash-table :test equal :count 3>");
  EXPECT_EQ(prin1(rt.make_hash_table(HashTest::Eql)), "#<hash-table :test eql :count 0>");
}

TEST_F(PrinterTest, FunctionsConditionsStreams) {
  EXPECT_EQ(eval_print("(defun my-fn (x) x) #'my-fn"), "#<function my-fn>");
  EXPECT_EQ(eval_print("(lambda (x) x)"), "#<function (lambda)>");
  EXPECT_EQ(eval_print("#'car"), "#<native car>");
  EXPECT_EQ(eval_print("(make-string-output-stream)"), "#<stream>");
  EXPECT_EQ(eval_print("(handler-case (error \"boom ~a\" 1) (error (c) c))"),
            "#<simple-error \"boom 1\">");
  EXPECT_EQ(lisp.print(lisp.eval("(handler-case (error \"boom\") (error (c) c))"), false), "boom");
}

TEST_F(PrinterTest, ForeignObjectsNameTheirClass) {
  static const ForeignClass kClass{"robot-arm", [](void*, Marker&) {}, [](void*) {}};
  EXPECT_EQ(prin1(rt.make_foreign(&kClass, nullptr)), "#<robot-arm>");
}

TEST_F(PrinterTest, ReadPrintRoundTrips) {
  const char* texts[] = {"nil",
                         "t",
                         "0",
                         "-1",
                         "2305843009213693951",
                         "1.0",
                         "-0.5",
                         "1.0e-10",
                         "6.02e23",
                         "\"\"",
                         "\"a\\\"b\"",
                         "\"back\\\\slash\"",
                         "#\\a",
                         "#\\Space",
                         "#\\Newline",
                         "#\\(",
                         "foo",
                         ":kw",
                         "|a b|",
                         "|x\\|y|",
                         "|12|",
                         "(1 2 3)",
                         "(a . b)",
                         "(a b . c)",
                         "((a) ((b)) (((c))))",
                         "'x",
                         "''x",
                         "#'f",
                         "`(a ,b ,@(c d))",
                         "#(1 (2) #(3))",
                         "(\"s\" #\\x 1.5 :k nil t)",
                         "(quote a b)",
                         "(nil (nil) . nil)",
                         "#()",
                         "(1 . 2.5)",
                         "|CamelCase|",
                         "CamelCase",
                         "1+",
                         "-",
                         "(a |.| b)",
                         "\"multi\nline\""};
  for (const char* text : texts) {
    Value a = read1(text);
    std::string printed = prin1(a);
    Value b = read1(printed);
    // equalp, because equal compares vectors by identity; the text comparison below
    // catches what equalp's case-folding would miss.
    EXPECT_TRUE(equalp(cx, a, b)) << text << " printed as " << printed;
    EXPECT_EQ(prin1(b), printed) << text;
  }
}

TEST_F(PrinterTest, MillionElementListPrintsIteratively) {
  Value list = Value::nil();
  for (int i = 0; i < 1'000'000; i++) list = rt.cons(Value::fixnum(i % 10), list);
  std::string out = prin1(list);
  EXPECT_EQ(out.size(), 2'000'001u);  // "(" + 1e6 digits + 999,999 spaces + ")"
  EXPECT_EQ(out.substr(0, 4), "(9 8");
}

TEST_F(PrinterTest, CircularListsPrintFinitely) {
  Value list = read1("(1 2 3)");
  cdr(cdr(list)).as<Cons>()->cdr = list;
  std::string out = prin1(list);
  EXPECT_LT(out.size(), 100u);
  EXPECT_EQ(out.substr(0, 7), "(1 2 3 ");
  EXPECT_EQ(out.substr(out.size() - 5), " ...)");
}

TEST_F(PrinterTest, HundredThousandDeepNestingOnTheMainStack) {
  constexpr int kDepth = 100'000;
  Value v = Value::object(rt.intern("x"));
  for (int i = 0; i < kDepth; i++) v = rt.cons(v, Value::nil());
  std::string out;
  run_on_main_stack(rt, [&] { out = prin1(v); });
  EXPECT_EQ(out.size(), 2u * kDepth + 1);
  EXPECT_EQ(out.substr(kDepth - 2, 5), "((x))");
}

TEST_F(PrinterTest, DeepNestingOnASmallStackIsALispError) {
  constexpr int kDepth = 5'000'000;
  Value v = Value::nil();
  for (int i = 0; i < kDepth; i++) v = rt.cons(v, Value::nil());
  Handle root(rt, v);
  // A fiber's C stack is far smaller than the main one; deep printing must end in a Lisp
  // error there, never a segfault.
  std::string type;
  Fiber fiber(
      rt,
      [&](Ctx& fcx) {
        try {
          print_to_string(fcx, root.get(), true);
        } catch (const LispThrow& t) {
          type = symbol_name(t.condition.get().as<Condition>()->kind);
        }
      },
      FiberStackSize{size_t{8} << 20, size_t{1} << 16});
  fiber.resume();
  EXPECT_EQ(type, "stack-exhausted");
}

}  // namespace
}  // namespace arplan
