// libFuzzer harness for Prolog: the input is Lisp text whose forms are fact groups
// (def-fact-group NAME (EXTENDABLE...) (<- HEAD BODY...)...) and queries. Each fact group is
// defined, each other form is run as a query and its first answers are forced and printed. A
// fresh sandboxed interpreter per input, with a step budget, a heap cap and modest depth
// limits, ends every input quickly. A Lisp or Prolog error is an expected outcome (it is
// printed, then the next form runs); only a crash, a leak, undefined behaviour or a hang is a
// finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/sandboxed_interpreter.hpp"
#include "reasoning/prolog/prolog.hpp"

namespace {

// Reads the forms one at a time, so a syntax error late in the input still lets the earlier
// forms run. An error in one form is printed (which exercises the messages) and the next form
// runs; once the step budget or heap cap is spent, every later form stops at its first step.
constexpr const char* kDriver = R"lisp(
(setf *prolog-depth-limit* 100000)
(lambda (text)
  (let ((start 0) (eof '#:eof))
    (loop
      (multiple-value-bind (form next) (read-from-string text nil eof :start start)
        (when (eq form eof) (return))
        (setf start next)
        (handler-case
            (if (and (consp form) (eq (car form) 'def-fact-group))
                (eval form)
                (do ((answers (prolog form) (lazy-cdr answers))
                     (n 0 (+ n 1)))
                    ((or (null answers) (>= n 8)))
                  (prin1-to-string (car answers))))
          (error (e) (princ-to-string e)))))))
)lisp";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  // A fresh interpreter per input: fact groups and asserted clauses would otherwise carry
  // over, and a crash would not replay alone.
  arplan::Interpreter lisp(arplan::fuzz::sandboxed_options());
  arplan::install_prolog(lisp.runtime());
  try {
    arplan::Handle driver = lisp.eval(kDriver, "<prolog-fuzzer>");
    lisp.call(driver, {lisp.string(text)});
  } catch (const arplan::Error&) {
    // A syntax error in the input, or an error the driver's handler let through.
  }
  return 0;
}
