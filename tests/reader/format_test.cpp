// format's directives, each against the output Common Lisp gives, and its errors.
#include <gtest/gtest.h>

#include "embedding/interpreter.hpp"

namespace arplan {
namespace {

class FormatTest : public ::testing::Test {
 protected:
  Interpreter lisp;
  // (format nil CONTROL ARGS...) where args is Lisp source text.
  std::string fmt(const std::string& control, const std::string& args = "") {
    std::string code = "(format nil " + lisp.print(lisp.string(control)) + " " + args + ")";
    return lisp.to_string(lisp.eval(code));
  }
  std::string error_of(const std::string& code) {
    try {
      lisp.eval(code);
    } catch (const Error& e) {
      return e.message();
    }
    ADD_FAILURE() << "no error from " << code;
    return "";
  }
};

TEST_F(FormatTest, Aesthetic) {
  EXPECT_EQ(fmt("~a", "\"hi\""), "hi");
  EXPECT_EQ(fmt("~A|~a", "'sym 42"), "sym|42");
  EXPECT_EQ(fmt("~a", "'(1 \"two\" #\\3)"), "(1 two 3)");
  EXPECT_EQ(fmt("~10a|", "\"abc\""), "abc       |");
  EXPECT_EQ(fmt("~10@a|", "\"abc\""), "       abc|");
  EXPECT_EQ(fmt("~5,,,'*a|", "1"), "1****|");
  EXPECT_EQ(fmt("~2a|", "\"long\""), "long|");
  EXPECT_EQ(fmt("~:a ~a", "nil nil"), "() nil");
  EXPECT_EQ(fmt("~a", "1.5"), "1.5");
}

TEST_F(FormatTest, Standard) {
  EXPECT_EQ(fmt("~s", "\"hi\""), "\"hi\"");
  EXPECT_EQ(fmt("~S", "#\\a"), "#\\a");
  EXPECT_EQ(fmt("~s", "'(a \"b\")"), "(a \"b\")");
  EXPECT_EQ(fmt("~8s|", "\"x\""), "\"x\"     |");
  EXPECT_EQ(fmt("~w", "\"q\""), "\"q\"");
}

TEST_F(FormatTest, Decimal) {
  EXPECT_EQ(fmt("~d", "42"), "42");
  EXPECT_EQ(fmt("~D", "-42"), "-42");
  EXPECT_EQ(fmt("~5d|", "42"), "   42|");
  EXPECT_EQ(fmt("~5,'0d", "42"), "00042");
  EXPECT_EQ(fmt("~@d ~@d", "5 -5"), "+5 -5");
  EXPECT_EQ(fmt("~:d", "1234567"), "1,234,567");
  EXPECT_EQ(fmt("~,,'.,4:d", "123456789"), "1.2345.6789");
  EXPECT_EQ(fmt("~d", "\"str\""), "str");
  EXPECT_EQ(fmt("~5d|", "1.5"), "  1.5|");
}

TEST_F(FormatTest, Radix) {
  EXPECT_EQ(fmt("~b ~o ~x ~X", "5 8 255 255"), "101 10 FF FF");
  EXPECT_EQ(fmt("~8,'0b", "5"), "00000101");
  EXPECT_EQ(fmt("~3r ~16r", "8 -255"), "22 -FF");
  EXPECT_EQ(fmt("~r", "123"), "one hundred twenty-three");
  EXPECT_EQ(fmt("~r", "0"), "zero");
  EXPECT_EQ(fmt("~r", "-1001"), "negative one thousand one");
  EXPECT_EQ(fmt("~r", "1000000"), "one million");
  EXPECT_EQ(fmt("~:r ~:r ~:r ~:r", "1 2 20 112"), "first second twentieth one hundred twelfth");
  EXPECT_EQ(fmt("~@r ~@r ~:@r", "1999 4 4"), "MCMXCIX IV IIII");
}

TEST_F(FormatTest, FixedFloat) {
  EXPECT_EQ(fmt("~,2f", "3.14159"), "3.14");
  EXPECT_EQ(fmt("~,2F", "2.5"), "2.50");
  EXPECT_EQ(fmt("~f", "3.14159"), "3.14159");
  EXPECT_EQ(fmt("~f", "1"), "1.0");
  EXPECT_EQ(fmt("~,3f", "2"), "2.000");
  EXPECT_EQ(fmt("~8,3f|", "3.14159"), "   3.142|");
  EXPECT_EQ(fmt("~,0f", "2.7"), "3.");
  EXPECT_EQ(fmt("~,2f", "-0.001"), "-0.00");
  EXPECT_EQ(fmt("~,1@f", "2.26"), "+2.3");
  EXPECT_EQ(fmt("~5,1,,'*f", "12345.6"), "*****");
  EXPECT_EQ(fmt("~f", "1e20"), "100000000000000000000.0");
  EXPECT_EQ(fmt("~4f", "3.14159"), "3.14");
  EXPECT_EQ(fmt("~,1,2f", "1.5"), "150.0");
  EXPECT_EQ(fmt("~,2f", "\"x\""), "x");
}

TEST_F(FormatTest, ExponentialGeneralMoney) {
  EXPECT_EQ(fmt("~e", "1.5"), "1.5e+0");
  EXPECT_EQ(fmt("~,2e", "1234.5"), "1.23e+3");
  EXPECT_EQ(fmt("~,2,2e", "0.00012"), "1.20e-04");
  EXPECT_EQ(fmt("~g", "2.5"), "2.5");
  EXPECT_EQ(fmt("~g", "1e20"), "1.0e+20");
  EXPECT_EQ(fmt("~$", "3.14159"), "3.14");
  EXPECT_EQ(fmt("~$", "-2"), "-2.00");
  EXPECT_EQ(fmt("~2,3$", "1.5"), "001.50");
  EXPECT_EQ(fmt("~,,8$|", "1.5"), "    1.50|");
  EXPECT_EQ(fmt("~,,8:@$|", "1.5"), "+   1.50|");
}

TEST_F(FormatTest, NewlinesAndLiterals) {
  EXPECT_EQ(fmt("a~%b"), "a\nb");
  EXPECT_EQ(fmt("~3%"), "\n\n\n");
  EXPECT_EQ(fmt("~&a~&~&b"), "a\nb");
  EXPECT_EQ(fmt("~~ ~3~"), "~ ~~~");
  EXPECT_EQ(fmt("~|"), "\f");
  EXPECT_EQ(fmt("one ~\n     two"), "one two");
  EXPECT_EQ(fmt("one ~:\n  two"), "one   two");
  EXPECT_EQ(fmt("one~@\n   two"), "one\ntwo");
}

TEST_F(FormatTest, CharactersAndPlurals) {
  EXPECT_EQ(fmt("~c", "#\\a"), "a");
  EXPECT_EQ(fmt("~:c ~:c", "#\\Space #\\b"), "Space b");
  EXPECT_EQ(fmt("~@c", "#\\a"), "#\\a");
  EXPECT_EQ(fmt("~d item~:p, ~d item~:p", "1 2"), "1 item, 2 items");
  EXPECT_EQ(fmt("~d pon~:@p ~d pon~:@p", "1 3"), "1 pony 3 ponies");
  EXPECT_EQ(fmt("~p~p", "0 1"), "s");
}

TEST_F(FormatTest, Iteration) {
  EXPECT_EQ(fmt("~{~a~^, ~}", "'(1 2 3)"), "1, 2, 3");
  EXPECT_EQ(fmt("~{~a~}", "nil"), "");
  EXPECT_EQ(fmt("~{~a=~a~^ ~}", "'(a 1 b 2)"), "a=1 b=2");
  EXPECT_EQ(fmt("~:{<~a ~a>~}", "'((a 1) (b 2))"), "<a 1><b 2>");
  EXPECT_EQ(fmt("~@{~a~^-~}", "1 2 3"), "1-2-3");
  EXPECT_EQ(fmt("~:@{~a~a~:^|~}", "'(a 1) '(b 2)"), "a1|b2");
  EXPECT_EQ(fmt("~:@{~a~a~^|~}", "'(a 1) '(b 2)"), "a1b2");  // ~^ looks at the sublist only
  EXPECT_EQ(fmt("~2{~a~}", "'(1 2 3 4)"), "12");
  EXPECT_EQ(fmt("~{x~:}", "nil"), "x");
  EXPECT_EQ(fmt("~:{~a~:^,~}", "'((1) (2) (3))"), "1,2,3");
  EXPECT_EQ(fmt("~{~{~a~}~^;~}", "'((1 2) (3))"), "12;3");
  EXPECT_EQ(fmt("~{hello~}", "'(1)"), "hello");  // a body taking no arguments still ends
  EXPECT_EQ(fmt("a~^b", ""), "a");
}

TEST_F(FormatTest, Conditionals) {
  EXPECT_EQ(fmt("~[zero~;one~;two~]", "1"), "one");
  EXPECT_EQ(fmt("~[zero~;one~]", "5"), "");
  EXPECT_EQ(fmt("~[zero~;one~:;many~]", "5"), "many");
  EXPECT_EQ(fmt("~1[a~;b~]"), "b");
  EXPECT_EQ(fmt("~:[no~;yes~] ~:[no~;yes~]", "nil 3"), "no yes");
  EXPECT_EQ(fmt("~@[x=~a~]|~@[y=~a~]", "5 nil"), "x=5|");
  EXPECT_EQ(fmt("~{~a~#[~; and ~:;, ~]~}", "'(a b c)"), "a, b and c");
}

TEST_F(FormatTest, GotoTabCaseRecursive) {
  EXPECT_EQ(fmt("~a ~:*~a", "1"), "1 1");
  EXPECT_EQ(fmt("~*~a", "1 2"), "2");
  EXPECT_EQ(fmt("~a ~a ~1@*~a", "1 2"), "1 2 2");
  EXPECT_EQ(fmt("ab~6tc"), "ab    c");
  EXPECT_EQ(fmt("abcdefg~4,3tx"), "abcdefg   x");
  EXPECT_EQ(fmt("ab~3@tc"), "ab   c");
  EXPECT_EQ(fmt("~(Hello World~)"), "hello world");
  EXPECT_EQ(fmt("~:(hello wORLD~)"), "Hello World");
  EXPECT_EQ(fmt("~@(hello world~)"), "Hello world");
  EXPECT_EQ(fmt("~:@(hello~)"), "HELLO");
  EXPECT_EQ(fmt("~(~a~)", "'ABC"), "abc");
  EXPECT_EQ(fmt("~? ~a", "\"<~a ~a>\" '(1 2) 3"), "<1 2> 3");
  EXPECT_EQ(fmt("~@? ~a", "\"<~a>\" 1 2"), "<1> 2");
  EXPECT_EQ(fmt("~v,'xd", "6 42"), "xxxx42");
  EXPECT_EQ(fmt("~#d", "1 2 3"), "  1");  // # is the count of arguments left
}

TEST_F(FormatTest, Destinations) {
  std::ostringstream out;
  Interpreter::Options options;
  options.output = &out;
  Interpreter io(options);
  EXPECT_TRUE(io.eval("(format t \"~a~%\" 1)").get().is_nil());
  io.eval("(format *standard-output* \"x\")");
  io.eval("(format t \"~&y~&\")");
  EXPECT_EQ(io.to_string(io.eval("(let ((s (make-string-output-stream)))"
                                 " (format s \"~a-~a\" 1 2) (get-output-stream-string s))")),
            "1-2");
  EXPECT_EQ(out.str(), "1\nx\ny\n");
}

TEST_F(FormatTest, ErrorsNameTheDirectiveAndTheControlString) {
  std::string m = error_of("(format nil \"abc ~q\" 1)");
  EXPECT_NE(m.find("unknown directive"), std::string::npos) << m;
  EXPECT_NE(m.find("~q"), std::string::npos) << m;
  EXPECT_NE(m.find("abc ~q"), std::string::npos) << m;
  m = error_of("(format nil \"~a and ~d\" 1)");
  EXPECT_NE(m.find("no argument left"), std::string::npos) << m;
  EXPECT_NE(m.find("~d"), std::string::npos) << m;
  EXPECT_NE(m.find("~a and ~d"), std::string::npos) << m;
  EXPECT_NE(error_of("(format nil \"~{~a\" '(1))").find("no closing directive"), std::string::npos);
  EXPECT_NE(error_of("(format nil \"~a~}\" 1)").find("no matching opening"), std::string::npos);
  EXPECT_NE(error_of("(format nil \"~\")").find("ends inside a directive"), std::string::npos);
  EXPECT_NE(error_of("(format nil \"~{~a~}\" 5)").find("expected a list"), std::string::npos);
  EXPECT_NE(error_of("(format nil \"~c\" 5)").find("character"), std::string::npos);
  EXPECT_NE(error_of("(format 5 \"x\")").find("destination"), std::string::npos);
  EXPECT_NE(error_of("(format nil 5)").find("control string"), std::string::npos);
  EXPECT_NE(error_of("(format nil \"~<~>\")").find("not supported"), std::string::npos);
}

TEST_F(FormatTest, AConditionPrintsItsMessage) {
  EXPECT_EQ(lisp.to_string(lisp.eval(
                "(handler-case (error \"bad ~a\" 7) (error (c) (format nil \"[~a]\" c)))")),
            "[bad 7]");
}

}  // namespace
}  // namespace arplan
