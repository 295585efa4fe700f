// Builds a list front to back in one pass. The head lives on the value stack, so the list
// under construction survives a collection while a native calls back into Lisp; construct it
// inside a StackMark scope.
#pragma once

#include "runtime/runtime.hpp"

namespace arplan {

class ListBuilder {
 public:
  explicit ListBuilder(Ctx& cx) : cx_(cx), head_(cx.push(Value::nil())) {}
  void add(Value v) {
    Value c = cx_.rt.cons(v, Value::nil());
    if (tail_) {
      tail_->cdr = c;
    } else {
      head_ = c;
    }
    tail_ = c.as<Cons>();
  }
  // Ends the list with `rest` instead of nil (shared, not copied).
  Value finish(Value rest = Value::nil()) {
    if (tail_) {
      tail_->cdr = rest;
      return head_;
    }
    return rest;
  }

 private:
  Ctx& cx_;
  Value& head_;
  Cons* tail_ = nullptr;
};

}  // namespace arplan
