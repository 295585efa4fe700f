// libFuzzer harness for plans: the input is Lisp text whose forms are definitions (defun,
// def-plan, defvar, ...) and plan bodies. A definition is evaluated; any other form runs as a
// top-level plan, `(top-level FORM)`, unless it is one already, and its value or failure is
// printed. Only the plan layer runs (tasks, par, pursue, fluents, failures; no simulator), in
// the same sandbox and limits as eval_fuzzer, on one interpreter reset after each input.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/plan_layers.hpp"
#include "fuzz/sandboxed_interpreter.hpp"

namespace {

// Reads the forms one at a time, so a syntax error late in the input still lets the earlier
// forms run; an error or a plan failure in one form is printed and the next form runs.
constexpr const char* kDriver = R"lisp(
(defun %plan-fuzzer-run (text)
  (let ((start 0) (eof '#:eof))
    (loop
      (multiple-value-bind (form next) (read-from-string text nil eof :start start)
        (when (eq form eof) (return))
        (setf start next)
        (handler-case
            (prin1-to-string
             (if (and (consp form)
                      (member (car form) '(defun defmacro defvar defparameter setq setf
                                           def-plan def-top-level-plan define-condition
                                           top-level)))
                 (eval form)
                 (eval (list 'top-level form))))
          (plan-failure (e) (princ-to-string e))
          (error (e) (princ-to-string e)))))))
)lisp";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // One interpreter for the whole run, reset after each input (reusable_interpreter.hpp).
  static auto* shared = new arplan::fuzz::ReusableInterpreter(arplan::fuzz::sandboxed_options(),
                                                              arplan::fuzz::plan_layers(kDriver));
  std::string_view text(reinterpret_cast<const char*>(data), size);
  arplan::Interpreter& lisp = shared->prepare(text);
  try {
    lisp.call("%plan-fuzzer-run", {lisp.string(text)});
  } catch (const arplan::Error&) {
    // An error the driver's handlers let through, e.g. a spent step budget.
  }
  shared->reset();
  return 0;
}
