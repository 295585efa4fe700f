// Lisp libraries compiled into the program (runtime/libraries.hpp): a user's definitions of the
// names a deferred library defines win in either order while the library keeps its own, and an
// error inside a library's code is reported at the user's form.
#include <gtest/gtest.h>

#include <sstream>

#include "embedding/interpreter.hpp"
#include "runtime/eval.hpp"

namespace arplan {
namespace {

constexpr const char* kLibrary = R"lisp(
(defun helper (x) (list :library x))
(defun uses-helper (x) (helper x))
(defmacro wrap (x) `(list :library-wrap ,x))
(defun uses-wrap (x) (wrap x))
(defvar *setting* :library)
(defun read-setting () *setting*)
(defun first-of (x) (car x))
)lisp";

class LibrariesTest : public ::testing::Test {
 protected:
  LibrariesTest() {
    lisp.runtime().defer_library("the test library", [](Ctx& cx) {
      eval_library_source(cx, kLibrary, "test/library.lisp");
    });
  }
  Interpreter::Options options() {
    Interpreter::Options o;
    o.errors = &errors;
    return o;
  }
  std::string show(std::string_view code) { return lisp.print(lisp.eval(code, "user.rpl")); }
  bool loaded() { return show("(fboundp 'uses-helper)") == "t"; }
  size_t notes(const std::string& name) {
    std::string note = "note: the user's definition of " + name + " shadows the test library's";
    size_t n = 0;
    for (size_t at = errors.str().find(note); at != std::string::npos;
         at = errors.str().find(note, at + 1))
      ++n;
    return n;
  }
  void define_all() {
    show("(defun helper (x) (list :user x))");
    show("(defmacro wrap (x) `(list :user-wrap ,x))");
    show("(defvar *setting* :user)");
  }
  void expect_user_wins_and_library_keeps_its_own() {
    EXPECT_EQ(show("(helper 1)"), "(:user 1)");
    EXPECT_EQ(show("(wrap 1)"), "(:user-wrap 1)");
    EXPECT_EQ(show("*setting*"), ":user");
    EXPECT_EQ(show("(uses-helper 1)"), "(:library 1)");
    EXPECT_EQ(show("(uses-wrap 1)"), "(:library-wrap 1)");
    EXPECT_EQ(show("(read-setting)"), ":user");  // one variable: the library reads the user's
    for (const char* name : {"helper", "wrap", "*setting*"}) EXPECT_EQ(notes(name), 1u) << name;
  }

  std::ostringstream errors;
  Interpreter lisp{options()};
};

TEST_F(LibrariesTest, UserDefinitionsBeforeTheLoadWinAndDoNotLoadIt) {
  define_all();
  EXPECT_FALSE(loaded());
  EXPECT_EQ(show("(helper 1)"), "(:user 1)");
  EXPECT_EQ(errors.str(), "");  // nothing to say until the library defines the names too
  EXPECT_EQ(show("(uses-helper 0)"), "(:library 0)");
  EXPECT_TRUE(loaded());
  expect_user_wins_and_library_keeps_its_own();
}

TEST_F(LibrariesTest, UserDefinitionsAfterTheLoadWin) {
  // The library's functions run, so their bodies are analysed, before the user's definitions.
  EXPECT_EQ(show("(list (uses-helper 0) (uses-wrap 0) (read-setting))"),
            "((:library 0) (:library-wrap 0) :library)");
  define_all();
  expect_user_wins_and_library_keeps_its_own();
  define_all();  // a second definition says nothing more
  for (const char* name : {"helper", "wrap", "*setting*"}) EXPECT_EQ(notes(name), 1u) << name;
}

TEST_F(LibrariesTest, OtherDefinitionsSayNothing) {
  show("(defun unrelated () 1) (defvar *unrelated* 2) (defmacro also-unrelated () 3)");
  show("(uses-helper 0)");
  show("(defun unrelated () 4)");
  EXPECT_EQ(errors.str(), "");
}

TEST_F(LibrariesTest, ErrorsInsideTheLibraryNameTheUsersForm) {
  try {
    lisp.eval("(defun go-on ()\n  (first-of 3))\n(go-on)", "user.rpl");
    FAIL() << "expected a type error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("user.rpl:2:3: error: type error", 0), 0u) << e.what();
    ASSERT_EQ(e.backtrace().size(), 3u) << e.what();
    EXPECT_EQ(e.backtrace()[0].rfind("car (test/library.lisp:", 0), 0u) << e.what();
    EXPECT_EQ(e.backtrace()[1], "first-of (user.rpl:2:3)");
  }
}

TEST_F(LibrariesTest, AUserFileNamedLikeALibraryFileIsTheUsers) {
  show("(uses-helper 0)");
  try {
    lisp.eval("(defun mine (x) (car x))\n(mine 3)", "test/library.lisp");
    FAIL() << "expected a type error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("test/library.lisp:1:17: error:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace arplan
