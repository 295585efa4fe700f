// Task fibers: interleaving through yield, per-fiber dynamic bindings, GC roots on suspended
// fibers, errors crossing the fiber boundary, and cleanups when a suspended fiber is destroyed.
#include "runtime/fiber.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "embedding/interpreter.hpp"
#include "runtime/errors.hpp"
#include "runtime/eval.hpp"
#include "runtime/printer.hpp"

namespace arplan {
namespace {

class FiberTest : public ::testing::Test {
 protected:
  Interpreter lisp;
  Runtime& rt = lisp.runtime();
  std::string eval_to_string(const std::string& code) { return lisp.print(lisp.eval(code)); }
};

TEST_F(FiberTest, TwoFibersInterleaveAndSeeTheirOwnSpecialBindings) {
  lisp.eval(R"(
    (defvar *who* :nobody)
    (defvar *log* nil)
    (defun worker (name)
      (let ((*who* name))
        (dotimes (i 3)
          (push (list i *who*) *log*)
          (yield))
        *who*)))");
  std::vector<std::string> results;
  auto body = [&](const char* name) {
    return [&, name](Ctx& cx) {
      Value r = eval_source(cx, std::string("(worker ") + name + ")", "fiber");
      results.push_back(print_to_string(cx, r));
    };
  };
  run_on_main_stack(rt, [&] {
    Fiber a(rt, body(":a"));
    Fiber b(rt, body(":b"));
    bool more_a = true, more_b = true;
    while (more_a || more_b) {
      if (more_a) more_a = a.resume();
      if (more_b) more_b = b.resume();
    }
  });
  EXPECT_EQ(eval_to_string("(reverse *log*)"), "((0 :a) (0 :b) (1 :a) (1 :b) (2 :a) (2 :b))");
  EXPECT_EQ(results, (std::vector<std::string>{":a", ":b"}));
  EXPECT_EQ(eval_to_string("*who*"), ":nobody");  // the global value was never touched
}

TEST_F(FiberTest, SuspendedFibersKeepTheirValuesAcrossCollections) {
  std::string result;
  run_on_main_stack(rt, [&] {
    Fiber f(rt, [&](Ctx& cx) {
      Value r = eval_source(cx,
                            "(let ((kept (list 1 2 3 (make-string 3 :initial-element #\\x))))"
                            "  (yield) kept)",
                            "fiber");
      result = print_to_string(cx, r);
    });
    ASSERT_TRUE(f.resume());
    // Make garbage and collect while the fiber holds `kept` only on its own stacks.
    eval_source(rt.main(), "(dotimes (i 200000) (list i i i))", "main");
    rt.collect(rt.main());
    EXPECT_FALSE(f.resume());
  });
  EXPECT_EQ(result, "(1 2 3 \"xxx\")");
}

TEST_F(FiberTest, LispErrorInAFiberReachesTheResumer) {
  bool caught = false;
  run_on_main_stack(rt, [&] {
    Fiber f(rt, [&](Ctx& cx) { eval_source(cx, "(car 42)", "fiber.rpl"); });
    try {
      f.resume();
    } catch (LispThrow& e) {
      caught = true;
      EXPECT_NE(condition_message(rt.main(), e.condition.get()).find("expected a list"),
                std::string::npos);
    }
    EXPECT_TRUE(f.finished());
  });
  EXPECT_TRUE(caught);
}

TEST_F(FiberTest, DestroyingASuspendedFiberRunsItsCleanups) {
  lisp.eval("(defvar *cleaned* nil)");
  run_on_main_stack(rt, [&] {
    auto f = std::make_unique<Fiber>(rt, [](Ctx& cx) {
      eval_source(cx, "(unwind-protect (yield) (setq *cleaned* t))", "fiber");
    });
    ASSERT_TRUE(f->resume());
    f.reset();
  });
  EXPECT_EQ(eval_to_string("*cleaned*"), "t");
}

TEST_F(FiberTest, DeepRecursionInAFiberIsALispError) {
  lisp.eval("(defun down (n) (if (= n 0) 0 (+ 1 (down (- n 1)))))");
  std::string outcome;
  run_on_main_stack(rt, [&] {
    Fiber f(
        rt,
        [&](Ctx& cx) {
          try {
            eval_source(cx, "(down 100000000)", "fiber");
          } catch (LispThrow& e) {
            outcome = condition_message(cx, e.condition.get());
          }
        },
        FiberStackSize{size_t{64} << 20, size_t{1} << 20});
    f.resume();
  });
  EXPECT_NE(outcome.find("stack exhausted"), std::string::npos) << outcome;
}

TEST_F(FiberTest, TenThousandFibersAreCheap) {
  lisp.eval("(defvar *count* 0)");
  run_on_main_stack(rt, [&] {
    std::vector<std::unique_ptr<Fiber>> fibers;
    for (int i = 0; i < 10000; ++i)
      fibers.push_back(std::make_unique<Fiber>(
          rt,
          [](Ctx& cx) { eval_source(cx, "(progn (yield) (setq *count* (+ *count* 1)))", "fiber"); },
          FiberStackSize{size_t{1} << 20, size_t{1} << 14}));
    for (auto& f : fibers) f->resume();
    for (auto& f : fibers) f->resume();
  });
  EXPECT_EQ(eval_to_string("*count*"), "10000");
}

// Resident memory now, in KiB.
long resident_kb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Under ASan, handing the 4 GiB main stack back once cleared its whole shadow, 512 MiB of
// memory and over a second per runtime (found as the fuzzers' 1.5 s per input).
TEST(FiberStacks, AnEndedRuntimeClearsOnlyTheStackItUsed) {
  { Interpreter warm_up; }
  const long before = resident_kb();
  for (int i = 0; i < 3; ++i) {
    Interpreter lisp;
    lisp.eval("(defun f (n) (if (= n 0) 0 (+ 1 (f (- n 1))))) (f 1000)");
  }
  EXPECT_LT(resident_kb() - before, 64 * 1024) << before << " KiB before";
}

}  // namespace
}  // namespace arplan
