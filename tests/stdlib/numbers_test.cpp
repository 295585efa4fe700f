// Arithmetic natives: fixnum overflow, exact integer division, mixed comparisons, rounding
// with two values, and the deterministic random generator.
#include "tests/stdlib/lisp_fixture.hpp"

namespace arplan {
namespace {

using NumbersTest = LispTest;

TEST_F(NumbersTest, ArithmeticOnIntegersAndFloats) {
  EXPECT_EQ(ev("(+)"), "0");
  EXPECT_EQ(ev("(*)"), "1");
  EXPECT_EQ(ev("(+ 1 2 3)"), "6");
  EXPECT_EQ(ev("(- 5)"), "-5");
  EXPECT_EQ(ev("(- 10 1 2)"), "7");
  EXPECT_EQ(ev("(* 2 3 4)"), "24");
  EXPECT_EQ(ev("(+ 1 0.5)"), "1.5");
  EXPECT_EQ(ev("(1+ 41)"), "42");
  EXPECT_EQ(ev("(1- 0)"), "-1");
}

TEST_F(NumbersTest, DivisionIsExactOrFloat) {
  EXPECT_EQ(ev("(/ 6 3)"), "2");
  EXPECT_EQ(ev("(/ 7 2)"), "3.5");
  EXPECT_EQ(ev("(/ 2)"), "0.5");
  EXPECT_EQ(ev("(/ 12 2 3)"), "2");
  EXPECT_EQ(error_type("(/ 1 0)"), "division-by-zero");
  EXPECT_EQ(error_type("(/ 1.0 0)"), "division-by-zero");
}

TEST_F(NumbersTest, OverflowSignalsInsteadOfWrapping) {
  EXPECT_EQ(ev("(+ most-positive-fixnum 0)"), "2305843009213693951");
  EXPECT_EQ(error_type("(+ most-positive-fixnum 1)"), "arithmetic-error");
  EXPECT_EQ(error_type("(- most-negative-fixnum 1)"), "arithmetic-error");
  EXPECT_EQ(error_type("(* most-positive-fixnum 2)"), "arithmetic-error");
  EXPECT_EQ(error_type("(* 3037000500 3037000500)"), "arithmetic-error");
  EXPECT_EQ(error_type("(abs most-negative-fixnum)"), "arithmetic-error");
  EXPECT_EQ(error_type("(expt 2 61)"), "arithmetic-error");
  EXPECT_EQ(error_type("(ash 1 61)"), "arithmetic-error");
  EXPECT_EQ(error_message("(* most-positive-fixnum 2)"), "integer overflow");
  EXPECT_EQ(ev("(expt 2 60)"), "1152921504606846976");
}

TEST_F(NumbersTest, TypeErrorsNameTheExpectedType) {
  EXPECT_EQ(error_type("(+ 1 'a)"), "type-error");
  EXPECT_EQ(error_type("(< 1 \"2\")"), "type-error");
  EXPECT_EQ(error_type("(= 'a)"), "type-error");
  EXPECT_EQ(error_type("(evenp 1.5)"), "type-error");
  EXPECT_NE(error_message("(+ 1 'a)").find("number"), std::string::npos);
}

TEST_F(NumbersTest, ComparisonsMixIntegersAndFloatsExactly) {
  EXPECT_EQ(ev("(= 1 1.0)"), "t");
  EXPECT_EQ(ev("(< 1 1.5 2)"), "t");
  EXPECT_EQ(ev("(< 1 3 2)"), "nil");
  EXPECT_EQ(ev("(<= 1 1 2)"), "t");
  EXPECT_EQ(ev("(>= 3 3 1)"), "t");
  EXPECT_EQ(ev("(/= 1 2 3)"), "t");
  EXPECT_EQ(ev("(/= 1 2 1)"), "nil");
  // 2^53+1 is not representable as a double; an exact comparison still tells them apart.
  EXPECT_EQ(ev("(= 9007199254740993 9007199254740992.0)"), "nil");
  EXPECT_EQ(ev("(> 9007199254740993 9007199254740992.0)"), "t");
  EXPECT_EQ(ev("(max 1 3 2)"), "3");
  EXPECT_EQ(ev("(min 4 -1 2.5)"), "-1");
}

TEST_F(NumbersTest, RoundingReturnsQuotientAndRemainder) {
  EXPECT_EQ(ev("(multiple-value-list (floor 7 2))"), "(3 1)");
  EXPECT_EQ(ev("(multiple-value-list (floor -7 2))"), "(-4 1)");
  EXPECT_EQ(ev("(multiple-value-list (ceiling 7 2))"), "(4 -1)");
  EXPECT_EQ(ev("(multiple-value-list (truncate -7 2))"), "(-3 -1)");
  EXPECT_EQ(ev("(multiple-value-list (round 5 2))"), "(2 1)");
  EXPECT_EQ(ev("(multiple-value-list (round 7 2))"), "(4 -1)");
  EXPECT_EQ(ev("(multiple-value-list (round -2.5))"), "(-2 -0.5)");
  EXPECT_EQ(ev("(multiple-value-list (floor 2.5))"), "(2 0.5)");
  EXPECT_EQ(ev("(floor 7 2)"), "3");
  EXPECT_EQ(error_type("(floor 1 0)"), "division-by-zero");
}

TEST_F(NumbersTest, ModAndRemFollowTheirDivisions) {
  EXPECT_EQ(ev("(mod -7 2)"), "1");
  EXPECT_EQ(ev("(rem -7 2)"), "-1");
  EXPECT_EQ(ev("(mod 7 -2)"), "-1");
  EXPECT_EQ(ev("(mod 5.5 2)"), "1.5");
  EXPECT_EQ(error_type("(mod 1 0)"), "division-by-zero");
}

TEST_F(NumbersTest, PowersRootsAndLogs) {
  EXPECT_EQ(ev("(expt 3 4)"), "81");
  EXPECT_EQ(ev("(expt 2 -1)"), "0.5");
  EXPECT_EQ(ev("(expt 2.0 3)"), "8.0");
  EXPECT_EQ(ev("(sqrt 16)"), "4.0");
  EXPECT_EQ(ev("(isqrt 17)"), "4");
  EXPECT_EQ(ev("(log 8 2)"), "3.0");
  EXPECT_EQ(ev("(exp 0)"), "1.0");
  EXPECT_EQ(error_type("(sqrt -1)"), "arithmetic-error");
  EXPECT_EQ(error_type("(log 0)"), "division-by-zero");
  EXPECT_EQ(ev("(gcd 12 18 -24)"), "6");
  EXPECT_EQ(ev("(lcm 4 6)"), "12");
  EXPECT_EQ(ev("(gcd)"), "0");
}

TEST_F(NumbersTest, PredicatesAndSign) {
  EXPECT_EQ(ev("(list (zerop 0) (zerop 0.0) (plusp 1) (minusp -1.5) (evenp 4) (oddp 4))"),
            "(t t t t t nil)");
  EXPECT_EQ(ev("(list (signum -5) (signum 0) (signum 2.5))"), "(-1 0 1.0)");
  EXPECT_EQ(ev("(float 3)"), "3.0");
  EXPECT_EQ(ev("(list (ash 1 10) (ash -8 -1) (logand 12 10) (logior 12 10) (logxor 12 10))"),
            "(1024 -4 8 14 6)");
}

TEST_F(NumbersTest, RandomIsDeterministicPerRuntime) {
  std::string first = ev("(list (random 1000) (random 1000) (random 1000))");
  Interpreter other;
  EXPECT_EQ(other.print(other.eval("(list (random 1000) (random 1000) (random 1000))")), first);
  EXPECT_EQ(ev("(let ((ok t)) (dotimes (i 1000) (let ((r (random 10)))"
               " (unless (and (>= r 0) (< r 10)) (setq ok nil)))) ok)"),
            "t");
  EXPECT_EQ(ev("(let ((r (random 2.0))) (and (floatp r) (>= r 0) (< r 2)))"), "t");
  EXPECT_EQ(ev("(let* ((s (make-random-state 7)) (a (random 100 s)) (s2 (make-random-state 7)))"
               " (= a (random 100 s2)))"),
            "t");
  EXPECT_EQ(error_type("(random 0)"), "type-error");
  EXPECT_EQ(error_type("(random -1.0)"), "type-error");
}

TEST_F(NumbersTest, ParseInteger) {
  EXPECT_EQ(ev("(parse-integer \"  42 \")"), "42");
  EXPECT_EQ(ev("(parse-integer \"-17\")"), "-17");
  EXPECT_EQ(ev("(parse-integer \"ff\" :radix 16)"), "255");
  EXPECT_EQ(ev("(multiple-value-list (parse-integer \"12abc\" :junk-allowed t))"), "(12 2)");
  EXPECT_EQ(ev("(parse-integer \"abc\" :junk-allowed t)"), "nil");
  EXPECT_EQ(ev("(parse-integer \"x123\" :start 1)"), "123");
  EXPECT_EQ(error_type("(parse-integer \"12abc\")"), "parse-error");
  EXPECT_EQ(error_type("(parse-integer \"\")"), "parse-error");
  EXPECT_EQ(error_type("(parse-integer \"99999999999999999999\")"), "arithmetic-error");
}

}  // namespace
}  // namespace arplan
