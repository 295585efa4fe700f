// String and character natives: comparisons returning mismatch indices, case conversion,
// trimming, designators, and the character class predicates.
#include "tests/stdlib/lisp_fixture.hpp"

namespace arplan {
namespace {

using StringsTest = LispTest;

TEST_F(StringsTest, Comparisons) {
  EXPECT_EQ(
      ev("(list (string= \"ab\" \"ab\") (string= \"ab\" \"AB\") (string-equal \"ab\" \"AB\"))"),
      "(t nil t)");
  EXPECT_EQ(ev("(string= 'abc \"abc\")"), "t");
  EXPECT_EQ(ev("(string= \"xabc\" \"abc\" :start1 1)"), "t");
  EXPECT_EQ(ev("(list (string< \"abc\" \"abd\") (string< \"ab\" \"abc\") (string< \"b\" \"a\"))"),
            "(2 2 nil)");
  EXPECT_EQ(ev("(list (string> \"b\" \"a\") (string<= \"a\" \"a\") (string>= \"a\" \"b\"))"),
            "(0 1 nil)");
  EXPECT_EQ(ev("(list (string/= \"abc\" \"abc\") (string/= \"abc\" \"abd\"))"), "(nil 2)");
  EXPECT_EQ(ev("(string-lessp \"ABC\" \"abd\")"), "2");
  EXPECT_EQ(error_type("(string= 1 \"1\")"), "type-error");
}

TEST_F(StringsTest, CaseConversionAndTrim) {
  EXPECT_EQ(ev("(string-upcase \"Hello, World\")"), "\"HELLO, WORLD\"");
  EXPECT_EQ(ev("(string-downcase \"Hello\")"), "\"hello\"");
  EXPECT_EQ(ev("(string-upcase \"hello\" :start 1 :end 3)"), "\"hELlo\"");
  EXPECT_EQ(ev("(string-capitalize \"hELLO wORLD 2nd\")"), "\"Hello World 2nd\"");
  EXPECT_EQ(ev("(string-upcase 'abc)"), "\"ABC\"");
  EXPECT_EQ(ev("(string-trim \" \" \"  a b  \")"), "\"a b\"");
  EXPECT_EQ(ev("(string-left-trim '(#\\x #\\y) \"xyxaxy\")"), "\"axy\"");
  EXPECT_EQ(ev("(string-right-trim \"xy\" \"xyxaxy\")"), "\"xyxa\"");
}

TEST_F(StringsTest, DesignatorsAndConstruction) {
  EXPECT_EQ(ev("(list (string 'foo) (string #\\a) (string \"s\") (string nil))"),
            "(\"foo\" \"a\" \"s\" \"nil\")");
  EXPECT_EQ(ev("(make-string 3 :initial-element #\\x)"), "\"xxx\"");
  EXPECT_EQ(ev("(let ((s (make-string 2 :initial-element #\\a))) (setf (char s 1) #\\b) s)"),
            "\"ab\"");
  EXPECT_EQ(ev("(let ((s (copy-seq \"ab\"))) (%setchar s 0 #\\z) s)"), "\"zb\"");
  EXPECT_EQ(ev("(list (char \"abc\" 1) (schar \"abc\" 2))"), "(#\\b #\\c)");
  EXPECT_EQ(error_type("(char \"abc\" 3)"), "type-error");
  EXPECT_EQ(error_type("(%setchar (copy-seq \"a\") 0 1)"), "type-error");
  // Bytes beyond ASCII pass through untouched.
  EXPECT_EQ(ev("(string-upcase \"h\xc3\xa9\")"), "\"H\xc3\xa9\"");
}

TEST_F(StringsTest, Characters) {
  EXPECT_EQ(ev("(list (char-code #\\A) (code-char 97) (char-upcase #\\a) (char-downcase #\\Q))"),
            "(65 #\\a #\\A #\\q)");
  EXPECT_EQ(ev("(list (char= #\\a #\\a #\\a) (char< #\\a #\\b #\\c) (char-equal #\\a #\\A)"
               " (char/= #\\a #\\b #\\a))"),
            "(t t t nil)");
  EXPECT_EQ(ev("(list (alpha-char-p #\\a) (alpha-char-p #\\1) (alphanumericp #\\1)"
               " (upper-case-p #\\A) (lower-case-p #\\A) (graphic-char-p #\\space))"),
            "(t nil t t nil t)");
  EXPECT_EQ(ev("(list (digit-char-p #\\7) (digit-char-p #\\f 16) (digit-char-p #\\g 16))"),
            "(7 15 nil)");
  EXPECT_EQ(ev("(list (digit-char 7) (digit-char 11 16) (digit-char 10))"), "(#\\7 #\\B nil)");
  EXPECT_EQ(error_type("(char-code \"a\")"), "type-error");
  EXPECT_EQ(error_type("(code-char -1)"), "type-error");
}

}  // namespace
}  // namespace arplan
