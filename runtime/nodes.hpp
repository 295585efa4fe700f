// The evaluator's pre-resolved node tree. The analyser (analyzer.cpp) turns each form into
// these once: variables become frame slots or closure upvalues, macros are expanded, and
// special forms become dedicated nodes.
//
// Why a tree-walker on fibers rather than a bytecode VM: RPL tasks are fibers with their own
// mmap'd C stacks, so native code (Prolog, process modules) can call back into Lisp and be
// suspended mid-call without a CPS transform; deep recursion is bounded by an address check of
// the remaining C stack plus a depth limit, never by a crash.
//
// Frames: a call's frame lives on the context's value stack. fp[0] holds the function, fp[1..]
// its parameters and locals. A variable captured by a closure and also assigned lives in a Box;
// captured but never assigned ones are copied into the closure (flat closures).
#pragma once

#include <memory>
#include <vector>

#include "runtime/errors.hpp"
#include "runtime/runtime.hpp"

namespace arplan {

struct Node {
  SourcePos pos;
  bool may_call = true;  // evaluating it may reach a safe point (so the GC may run)
  virtual ~Node() = default;
  virtual Value eval(Ctx& cx, Value* fp) const = 0;
};

// Where a variable lives once analysis is complete.
struct VarInfo;
struct LambdaInfo;
struct VarAccess {
  enum Kind : uint8_t { Local, LocalBoxed, Upval, UpvalBoxed };
  Kind kind = Local;
  uint32_t index = 0;  // frame slot or upvalue index
  VarInfo* var = nullptr;
  LambdaInfo* from = nullptr;  // the lambda in which the access happens
  Value load(const Value* fp) const {
    switch (kind) {
      case Local:
        return fp[index];
      case LocalBoxed:
        return fp[index].as<Box>()->value;
      case Upval:
        return fp[0].as<Closure>()->upvals[index];
      case UpvalBoxed:
        return fp[0].as<Closure>()->upvals[index].as<Box>()->value;
    }
    return {};
  }
  void store(Value* fp, Value v) const {
    switch (kind) {
      case Local:
        fp[index] = v;
        break;
      case LocalBoxed:
        fp[index].as<Box>()->value = v;
        break;
      case Upval:
        fp[0].as<Closure>()->upvals[index] = v;
        break;
      case UpvalBoxed:
        fp[0].as<Closure>()->upvals[index].as<Box>()->value = v;
        break;
    }
  }
};

// A binding target: a fresh frame slot (boxed if captured and assigned) or a special variable.
struct BindTarget {
  uint32_t slot = 0;
  bool boxed = false;
  Symbol* special = nullptr;  // dynamic binding instead of a slot
  VarInfo* var = nullptr;     // resolved into slot/boxed after analysis
};

struct LambdaList;
struct Param {
  BindTarget target;
  Node* init = nullptr;  // default for &optional/&key; nullptr means nil
  BindTarget supplied;   // supplied-p variable, when given
  bool has_supplied = false;
  Value keyword;                    // for &key
  std::unique_ptr<LambdaList> sub;  // a destructuring pattern in place of a variable
};

struct LambdaList {
  std::vector<Param> required, optional, keys, aux;
  bool has_rest = false, has_keys = false, allow_other_keys = false, has_whole = false;
  Param rest, whole;
  bool simple() const {
    return optional.empty() && keys.empty() && aux.empty() && !has_rest && !has_keys &&
           !has_whole && all_plain(required);
  }
  static bool all_plain(const std::vector<Param>& ps) {
    for (auto& p : ps)
      if (p.sub || p.target.special) return false;
    return true;
  }
};

struct Capture {
  bool from_parent_slot;  // else from the parent closure's upvalues
  uint32_t index;
};

struct CodeBody {
  std::vector<std::unique_ptr<Node>> nodes;  // every node of this lambda (not of inner ones)
  Node* body = nullptr;  // null while analysis is deferred: Code::constants[0] is the form
  LambdaList params;
  bool simple = true;                    // required parameters only, none boxed or special
  std::vector<uint32_t> boxed_required;  // required parameter slots to box at entry
  uint32_t nrequired = 0;
  uint32_t nslots = 0;  // parameters and locals
  std::vector<Capture> captures;
  SourcePos pos;
};

// Calls the function in base[0] with base[1..nargs]; `site` is the calling form's position.
// Leaves cx.sp as it found it past the arguments. Safe point.
Value apply_function(Ctx& cx, Value* base, int nargs, const SourcePos* site);

// Binds a lambda list from args into the frame at fp (used for &optional/&key/&rest lambdas
// and for destructuring).
void bind_lambda_list(Ctx& cx, Value* fp, const LambdaList& ll, const Value* args, int nargs,
                      Value whole, const SourcePos& pos);

// GC, step budget and interrupt checks; called at function entry and loop back-edges.
void safe_point_slow(Ctx& cx);
inline void safe_point(Ctx& cx) {
  Runtime& rt = cx.rt;
  if (++rt.steps_taken >= rt.next_poll || rt.heap().wants_collection()) safe_point_slow(cx);
}

}  // namespace arplan
