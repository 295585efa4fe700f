// Generic sequence natives over lists, vectors and strings: the keyword protocol, results of
// the right type, stable sorting, and reduce/map/concatenate/coerce.
#include "tests/stdlib/lisp_fixture.hpp"

namespace arplan {
namespace {

using SequencesTest = LispTest;

TEST_F(SequencesTest, LengthEltSubseq) {
  EXPECT_EQ(ev("(list (length '(1 2)) (length #(1 2 3)) (length \"abcd\") (length nil))"),
            "(2 3 4 0)");
  EXPECT_EQ(error_type("(length '(1 . 2))"), "type-error");
  EXPECT_EQ(error_type("(length 5)"), "type-error");
  EXPECT_EQ(ev("(list (elt '(a b) 1) (elt #(a b) 0) (elt \"ab\" 1))"), "(b a #\\b)");
  EXPECT_EQ(error_type("(elt '(a) 3)"), "type-error");
  EXPECT_EQ(ev("(list (subseq '(1 2 3 4) 1 3) (subseq #(1 2 3) 1) (subseq \"hello\" 1 3))"),
            "((2 3) #(2 3) \"el\")");
  EXPECT_EQ(error_type("(subseq \"abc\" 2 1)"), "type-error");
  EXPECT_EQ(error_type("(subseq \"abc\" 0 4)"), "type-error");
  EXPECT_EQ(ev("(let ((v (vector 1 2))) (%setelt v 0 9) v)"), "#(9 2)");
}

TEST_F(SequencesTest, ReverseAndNreverse) {
  EXPECT_EQ(ev("(list (reverse '(1 2 3)) (reverse #(1 2)) (reverse \"abc\"))"),
            "((3 2 1) #(2 1) \"cba\")");
  EXPECT_EQ(ev("(nreverse (list 1 2 3))"), "(3 2 1)");
  EXPECT_EQ(ev("(let ((v (vector 1 2 3))) (nreverse v) v)"), "#(3 2 1)");
}

TEST_F(SequencesTest, FindPositionCount) {
  EXPECT_EQ(ev("(find 3 '(1 2 3))"), "3");
  EXPECT_EQ(ev("(find #\\b \"abc\")"), "#\\b");
  EXPECT_EQ(ev("(find 'b '((a 1) (b 2)) :key #'car)"), "(b 2)");
  EXPECT_EQ(ev("(find-if #'evenp #(1 3 4 6))"), "4");
  EXPECT_EQ(ev("(find-if #'evenp '(1 2 3 4) :from-end t)"), "4");
  EXPECT_EQ(ev("(position 3 '(1 2 3 3))"), "2");
  EXPECT_EQ(ev("(position 3 '(1 2 3 3) :from-end t)"), "3");
  EXPECT_EQ(ev("(position #\\c \"abcabc\" :start 3)"), "5");
  EXPECT_EQ(ev("(position-if #'oddp '(2 4))"), "nil");
  EXPECT_EQ(ev("(count 1 '(1 2 1 1))"), "3");
  EXPECT_EQ(ev("(count-if #'alpha-char-p \"a1b2\")"), "2");
  EXPECT_EQ(ev("(count 1 '(1 2 1 1) :end 2)"), "1");
}

TEST_F(SequencesTest, RemoveAndSubstitute) {
  EXPECT_EQ(ev("(remove 1 '(1 2 1 3))"), "(2 3)");
  EXPECT_EQ(ev("(remove 1 '(1 2 1 3) :count 1)"), "(2 1 3)");
  EXPECT_EQ(ev("(remove 1 '(1 2 1 3) :count 1 :from-end t)"), "(1 2 3)");
  EXPECT_EQ(ev("(remove #\\a \"banana\")"), "\"bnn\"");
  EXPECT_EQ(ev("(remove-if #'evenp #(1 2 3 4))"), "#(1 3)");
  EXPECT_EQ(ev("(remove-if-not #'evenp '(1 2 3 4))"), "(2 4)");
  EXPECT_EQ(ev("(delete 2 (list 1 2 3))"), "(1 3)");
  EXPECT_EQ(ev("(substitute 0 1 '(1 2 1))"), "(0 2 0)");
  EXPECT_EQ(ev("(substitute #\\- #\\space \"a b c\")"), "\"a-b-c\"");
  EXPECT_EQ(ev("(substitute-if 'big (lambda (x) (> x 5)) #(1 9 3 7))"), "#(1 big 3 big)");
  EXPECT_EQ(ev("(remove-duplicates '(1 2 1 3 2))"), "(1 3 2)");
  EXPECT_EQ(ev("(remove-duplicates '(1 2 1 3 2) :from-end t)"), "(1 2 3)");
  EXPECT_EQ(ev("(remove-duplicates \"abcab\")"), "\"cab\"");
  EXPECT_EQ(ev("(remove-duplicates '(\"a\" \"A\") :test #'string-equal)"), "(\"A\")");
}

TEST_F(SequencesTest, Reduce) {
  EXPECT_EQ(ev("(reduce #'+ '(1 2 3 4))"), "10");
  EXPECT_EQ(ev("(reduce #'+ nil)"), "0");
  EXPECT_EQ(ev("(reduce #'+ '(5))"), "5");
  EXPECT_EQ(ev("(reduce #'list '(1 2 3))"), "((1 2) 3)");
  EXPECT_EQ(ev("(reduce #'list '(1 2 3) :from-end t)"), "(1 (2 3))");
  EXPECT_EQ(ev("(reduce #'cons '(1 2) :initial-value nil :from-end t)"), "(1 2)");
  EXPECT_EQ(ev("(reduce #'+ #((1) (2)) :key #'car :initial-value 10)"), "13");
  EXPECT_EQ(ev("(reduce #'max \"\" :initial-value 0)"), "0");
}

TEST_F(SequencesTest, Quantifiers) {
  EXPECT_EQ(ev("(list (some #'evenp '(1 2)) (every #'evenp '(2 4)) (notany #'evenp '(1 3))"
               " (notevery #'evenp '(2 3)))"),
            "(t t t t)");
  EXPECT_EQ(ev("(some (lambda (x) (and (> x 1) (* x 10))) #(1 2 3))"), "20");
  EXPECT_EQ(ev("(every #'< '(1 2) '(2 3 0))"), "t");
  EXPECT_EQ(ev("(every #'evenp nil)"), "t");
}

TEST_F(SequencesTest, MapConcatenateCoerce) {
  EXPECT_EQ(ev("(map 'list #'+ '(1 2) #(10 20 30))"), "(11 22)");
  EXPECT_EQ(ev("(map 'vector #'char-upcase \"ab\")"), "#(#\\A #\\B)");
  EXPECT_EQ(ev("(map 'string #'char-upcase \"ab\")"), "\"AB\"");
  EXPECT_EQ(ev("(let ((n 0)) (list (map nil (lambda (x) (setq n (+ n x))) '(1 2)) n))"), "(nil 3)");
  EXPECT_EQ(ev("(concatenate 'string \"ab\" '(#\\c) #(#\\d))"), "\"abcd\"");
  EXPECT_EQ(ev("(concatenate 'list '(1) #(2) \"c\")"), "(1 2 #\\c)");
  EXPECT_EQ(ev("(concatenate 'vector '(1) #(2))"), "#(1 2)");
  EXPECT_EQ(error_type("(concatenate 'string '(1))"), "type-error");
  EXPECT_EQ(error_type("(map 'hash-table #'identity '(1))"), "type-error");
  EXPECT_EQ(ev("(list (coerce '(1 2) 'vector) (coerce \"ab\" 'list) (coerce #(#\\x) 'string))"),
            "(#(1 2) (#\\a #\\b) \"x\")");
  EXPECT_EQ(ev("(list (coerce 2 'float) (coerce \"a\" 'character))"), "(2.0 #\\a)");
}

TEST_F(SequencesTest, SortIsStableAndInPlace) {
  EXPECT_EQ(ev("(sort (list 3 1 2) #'<)"), "(1 2 3)");
  EXPECT_EQ(ev("(sort (vector 3 1 2) #'>)"), "#(3 2 1)");
  EXPECT_EQ(ev("(sort (copy-seq \"hello\") #'char<)"), "\"ehllo\"");
  EXPECT_EQ(ev("(stable-sort (list '(b 1) '(a 2) '(b 0) '(a 1)) #'string< :key #'car)"),
            "((a 2) (a 1) (b 1) (b 0))");
  EXPECT_EQ(ev("(let ((l (list 5 4 3 2 1))) (sort l (lambda (a b) (gc) (< a b))))"), "(1 2 3 4 5)");
  EXPECT_EQ(ev("(let ((v (make-array 1000))) (dotimes (i 1000) (setf (aref v i) (- 1000 i)))"
               " (sort v #'<) (list (aref v 0) (aref v 999)))"),
            "(1 1000)");
  EXPECT_EQ(error_type("(sort '(1 a) #'<)"), "type-error");
}

TEST_F(SequencesTest, FillReplaceSearchMismatch) {
  EXPECT_EQ(ev("(fill (list 1 2 3) 0 :start 1)"), "(1 0 0)");
  EXPECT_EQ(ev("(fill (make-string 3) #\\z)"), "\"zzz\"");
  EXPECT_EQ(ev("(replace (list 1 2 3 4) '(a b) :start1 1)"), "(1 a b 4)");
  EXPECT_EQ(ev("(let ((s (copy-seq \"abcdef\"))) (replace s s :start1 2) s)"), "\"ababcd\"");
  EXPECT_EQ(ev("(search \"lo\" \"hello\")"), "3");
  EXPECT_EQ(ev("(search '(2 3) #(1 2 3 2 3) :from-end t)"), "3");
  EXPECT_EQ(ev("(search \"x\" \"abc\")"), "nil");
  EXPECT_EQ(ev("(search \"\" \"abc\")"), "0");
  EXPECT_EQ(ev("(mismatch \"abcd\" \"abxd\")"), "2");
  EXPECT_EQ(ev("(mismatch '(1 2) '(1 2))"), "nil");
  EXPECT_EQ(ev("(mismatch \"ab\" \"abc\")"), "2");
  EXPECT_EQ(ev("(mismatch \"xbc\" \"abc\" :from-end t)"), "1");
}

}  // namespace
}  // namespace arplan
