// The printing and stream natives as Lisp code sees them: where output goes, what each
// function returns (values included), and the end-of-file conventions of the readers.
#include <gtest/gtest.h>

#include <sstream>

#include "embedding/interpreter.hpp"

namespace arplan {
namespace {

class IoTest : public ::testing::Test {
 protected:
  IoTest() : lisp(options()) {}
  Interpreter::Options options() {
    Interpreter::Options o;
    o.output = &out;
    o.errors = &err;
    return o;
  }
  std::ostringstream out, err;
  Interpreter lisp;

  std::string str(std::string_view code) { return lisp.to_string(lisp.eval(code)); }
  std::string printed(std::string_view code) { return lisp.print(lisp.eval(code)); }
  std::string error_type(std::string_view code) {
    try {
      lisp.eval(code);
    } catch (const Error& e) {
      return e.condition_type();
    }
    return "no error";
  }
};

TEST_F(IoTest, PrintFunctionsWriteToStandardOutput) {
  lisp.eval(
      "(print \"a\") (prin1 \"b\") (princ \"c\") (terpri) (write-line \"d\")"
      "(write-string \"e\") (write-char #\\f) (fresh-line) (fresh-line)");
  EXPECT_EQ(out.str(), "\n\"a\" \"b\"c\nd\nef\n");
}

TEST_F(IoTest, PrintFunctionsReturnTheirArgument) {
  EXPECT_EQ(printed("(prin1 '(1 2))"), "(1 2)");
  EXPECT_EQ(printed("(princ 3)"), "3");
  EXPECT_EQ(printed("(print 'x)"), "x");
  EXPECT_EQ(printed("(terpri)"), "nil");
  EXPECT_EQ(printed("(write-line \"s\")"), "\"s\"");
}

TEST_F(IoTest, StreamDesignators) {
  lisp.eval("(princ 1 t) (princ 2 nil) (princ 3 *standard-output*)");
  lisp.eval("(princ 4 *error-output*) (format *error-output* \"~a\" 5)");
  EXPECT_EQ(out.str(), "123");
  EXPECT_EQ(err.str(), "45");
  EXPECT_EQ(error_type("(princ 1 5)"), "type-error");
  EXPECT_EQ(error_type("(princ 1 (make-string-input-stream \"x\"))"), "type-error");
}

TEST_F(IoTest, RebindingStandardOutputCapturesOutput) {
  EXPECT_EQ(str("(let ((s (make-string-output-stream)))"
                "  (let ((*standard-output* s)) (princ \"in\") (print 1))"
                "  (get-output-stream-string s))"),
            "in\n1 ");
  EXPECT_EQ(out.str(), "");
}

TEST_F(IoTest, StringOutputStreams) {
  EXPECT_EQ(str("(let ((s (make-string-output-stream)))"
                "  (write-string \"abc\" s :start 1) (write-char #\\! s)"
                "  (write-line \"xyz\" s :end 2) (get-output-stream-string s))"),
            "bc!xy\n");
  EXPECT_EQ(printed("(let ((s (make-string-output-stream))) (princ 1 s)"
                    " (list (get-output-stream-string s) (get-output-stream-string s)))"),
            "(\"1\" \"\")");
  EXPECT_EQ(printed("(let ((s (make-string-output-stream)))"
                    " (list (fresh-line s) (princ 1 s) (fresh-line s) (fresh-line s)))"),
            "(nil 1 t nil)");
  EXPECT_EQ(error_type("(write-string \"abc\" nil :end 9)"), "error");
}

TEST_F(IoTest, ToStringFunctions) {
  EXPECT_EQ(str("(prin1-to-string \"a\")"), "\"a\"");
  EXPECT_EQ(str("(princ-to-string \"a\")"), "a");
  EXPECT_EQ(str("(write-to-string '(1 \"x\"))"), "(1 \"x\")");
  EXPECT_EQ(str("(write-to-string \"x\" :escape nil)"), "x");
  EXPECT_EQ(str("(let ((*print-escape* nil)) (write-to-string \"x\"))"), "x");
  EXPECT_EQ(error_type("(write-to-string 1 :bogus 2)"), "program-error");
  lisp.eval("(write \"w\" :stream t) (write \"v\" :escape nil)");
  EXPECT_EQ(out.str(), "\"w\"v");
}

TEST_F(IoTest, ReadFromStringReturnsFormAndIndex) {
  EXPECT_EQ(printed("(multiple-value-list (read-from-string \"(a b) c\"))"), "((a b) 5)");
  EXPECT_EQ(printed("(multiple-value-list (read-from-string \"abc def\"))"), "(abc 4)");
  EXPECT_EQ(printed("(multiple-value-list (read-from-string \"abc def\" t nil :start 4))"),
            "(def 7)");
  EXPECT_EQ(printed("(read-from-string \"\" nil :eof)"), ":eof");
  EXPECT_EQ(printed("(read-from-string \"  ; just a comment\" nil 'none)"), "none");
  EXPECT_EQ(printed("(read-from-string \"12345\" t nil :end 3)"), "123");
  EXPECT_EQ(error_type("(read-from-string \"\")"), "end-of-file");
  EXPECT_EQ(error_type("(read-from-string \"(a b\")"), "end-of-file");
  EXPECT_EQ(error_type("(read-from-string \")\")"), "reader-error");
  EXPECT_EQ(error_type("(read-from-string \"x\" t nil :start 5)"), "error");
}

TEST_F(IoTest, ReadFromStringThenEvalRoundTrips) {
  EXPECT_EQ(printed("(eval (read-from-string \"(+ 1 2)\"))"), "3");
  EXPECT_EQ(printed("(equal (read-from-string (prin1-to-string '(a \"b\" #\\c 1.5 :d)))"
                    "       '(a \"b\" #\\c 1.5 :d))"),
            "t");
}

TEST_F(IoTest, StringInputStreams) {
  EXPECT_EQ(printed("(let ((s (make-string-input-stream \"one\ntwo\")))"
                    "  (list (multiple-value-list (read-line s))"
                    "        (multiple-value-list (read-line s))"
                    "        (read-line s nil :done)))"),
            "((\"one\" nil) (\"two\" t) :done)");
  EXPECT_EQ(error_type("(read-line (make-string-input-stream \"\"))"), "end-of-file");
  EXPECT_EQ(printed("(let ((s (make-string-input-stream \"  ab\")))"
                    "  (list (peek-char nil s) (peek-char t s) (read-char s) (read-char s)"
                    "        (read-char s nil 'eof)))"),
            "(#\\Space #\\a #\\a #\\b eof)");
  EXPECT_EQ(printed("(let ((s (make-string-input-stream \"xy\")))"
                    "  (read-char s) (unread-char #\\x s) (read-char s))"),
            "#\\x");
  EXPECT_EQ(printed("(let ((s (make-string-input-stream \"abcdef\" 2 4))) (read-line s))"),
            "\"cd\"");
  EXPECT_EQ(printed("(let ((s (make-string-input-stream \"(1 2) foo 3\")))"
                    "  (list (read s) (read s) (read s) (read s nil :end)))"),
            "((1 2) foo 3 :end)");
  EXPECT_EQ(error_type("(read (make-string-input-stream \"\"))"), "end-of-file");
  EXPECT_EQ(error_type("(read-line 5)"), "type-error");
}

TEST_F(IoTest, StreamPredicates) {
  EXPECT_EQ(printed("(list (streamp *standard-output*) (streamp 1)"
                    " (input-stream-p (make-string-input-stream \"\"))"
                    " (output-stream-p *standard-output*) (finish-output) (force-output))"),
            "(t nil t t nil nil)");
}

TEST_F(IoTest, WithOutputToStringFromThePrelude) {
  EXPECT_EQ(str("(with-output-to-string (s) (princ 1 s) (format s \"~a\" 2))"), "12");
  EXPECT_EQ(str("(with-output-to-string (*standard-output*) (princ 'x) (terpri))"), "x\n");
}

TEST_F(IoTest, PrintingACircularListFromLispTerminates) {
  std::string s = str("(let ((l (list 1 2))) (setf (cdr (cdr l)) l) (prin1-to-string l))");
  EXPECT_EQ(s.substr(s.size() - 5), " ...)");
}

}  // namespace
}  // namespace arplan
