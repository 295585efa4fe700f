// A host program embedding ARPlan's Lisp: define a native, evaluate code, call back into Lisp,
// and catch a Lisp error as a C++ exception.
#include <iostream>

#include "embedding/interpreter.hpp"

int main() {
  arplan::Interpreter lisp;
  lisp.define_native(
      "robot-battery", [](arplan::Interpreter& in, const arplan::Args&) { return in.real(0.87); },
      0, "The battery level reported by the host, 0..1.");
  lisp.eval("(defun low-battery-p (threshold) (< (robot-battery) threshold))");
  arplan::Handle low = lisp.call("low-battery-p", {lisp.real(0.9)});
  std::cout << "battery low: " << (lisp.truthy(low) ? "yes" : "no") << "\n";
  std::cout << "(* 6 7) = " << lisp.to_integer(lisp.eval("(* 6 7)")) << "\n";
  try {
    lisp.eval("(car 'not-a-list)", "host.rpl");
  } catch (const arplan::Error& e) {
    std::cout << "Lisp error (" << e.condition_type() << "): " << e.message() << "\n";
  }
  return 0;
}
