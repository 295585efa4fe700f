// The Lisp printer: values to text, in prin1 style (escape = true: output the reader reads
// back) or princ style (escape = false: for people). Lists print iteratively along their cdrs;
// only car-direction nesting recurses, guarded by cx.check_c_stack().
#pragma once

#include <string>

#include "runtime/runtime.hpp"

namespace arplan {

// Appends the printed form of v to out. Printing a condition in princ style asks for its
// message, which may call Lisp (and so collect garbage); v itself is kept rooted meanwhile.
void print_value(Ctx& cx, std::string& out, Value v, bool escape);
std::string print_to_string(Ctx& cx, Value v, bool escape = true);

// A double in the shortest form that reads back as the same double, always with a '.' or an
// exponent (1.0, 0.1, 1.5e20, -0.0); #<nan>, #<inf> and #<-inf> for the non-finite ones.
void print_float(std::string& out, double d);

// Appends a character as write-char outputs it: codes below 256 as one byte (strings are
// bytes), larger code points as UTF-8.
void put_character(std::string& out, uint32_t code);

}  // namespace arplan
