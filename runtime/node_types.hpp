// The concrete nodes. Each eval is small; the analyser decides which node a form becomes, so
// no node re-inspects its source form at run time.
#pragma once

#include <vector>

#include "runtime/nodes.hpp"

namespace arplan {

[[noreturn]] void unbound_variable(Ctx& cx, Symbol* s, const SourcePos& pos);
[[noreturn]] void undefined_function(Ctx& cx, Symbol* s, const SourcePos& pos);
void bind_target(Ctx& cx, Value* fp, const BindTarget& t, Value v);
Value make_closure(Ctx& cx, Value* fp, Code* code);
bool condition_matches(Ctx& cx, Value condition, Value type_spec);

struct ConstNode : Node {
  ConstNode() { may_call = false; }
  Value value;
  Value eval(Ctx&, Value*) const override { return value; }
};

struct VarRefNode : Node {
  VarRefNode() { may_call = false; }
  VarAccess access;
  Value eval(Ctx&, Value* fp) const override { return access.load(fp); }
};

struct GlobalRefNode : Node {
  GlobalRefNode() { may_call = false; }
  Symbol* symbol;
  Value eval(Ctx& cx, Value*) const override {
    Value v = symbol->is_special() ? cx.symbol_value(symbol) : symbol->value;
    if (v.is_unbound()) unbound_variable(cx, symbol, pos);
    return v;
  }
};

struct FunctionRefNode : Node {
  FunctionRefNode() { may_call = false; }
  Symbol* symbol;
  Value eval(Ctx& cx, Value*) const override {
    Value v = cx.symbol_value(symbol);
    if (!is_function(v)) undefined_function(cx, symbol, pos);
    return v;
  }
};

struct VarSetNode : Node {
  VarAccess access;
  Node* value;
  Value eval(Ctx& cx, Value* fp) const override {
    Value v = value->eval(cx, fp);
    cx.mv_count = 1;
    access.store(fp, v);
    return v;
  }
};

struct GlobalSetNode : Node {
  Symbol* symbol;
  Node* value;
  Value eval(Ctx& cx, Value* fp) const override {
    Value v = value->eval(cx, fp);
    cx.mv_count = 1;
    cx.set_symbol_value(symbol, v);
    return v;
  }
};

struct IfNode : Node {
  Node *test, *then, *otherwise;
  Value eval(Ctx& cx, Value* fp) const override {
    bool t = test->eval(cx, fp).truthy();
    cx.mv_count = 1;
    return (t ? then : otherwise)->eval(cx, fp);
  }
};

struct PrognNode : Node {
  std::vector<Node*> forms;  // at least one
  Value eval(Ctx& cx, Value* fp) const override {
    size_t last = forms.size() - 1;
    for (size_t i = 0; i < last; ++i) forms[i]->eval(cx, fp);
    cx.mv_count = 1;
    return forms[last]->eval(cx, fp);
  }
};

struct LetNode : Node {
  std::vector<std::pair<BindTarget, Node*>> bindings;
  bool sequential = false;  // let* rather than let
  bool binds_specials = false;
  Node* body;
  Value eval(Ctx& cx, Value* fp) const override;
};

struct LambdaNode : Node {
  LambdaNode() { may_call = false; }
  Code* code;
  Value eval(Ctx& cx, Value* fp) const override { return make_closure(cx, fp, code); }
};

// Pushes f (before any argument runs, so it is rooted) and the evaluated arguments as a frame
// base, and calls.
inline Value call_with(Ctx& cx, Value* fp, Value f, const std::vector<Node*>& args,
                       const SourcePos* site) {
  Value* base = cx.sp;
  if (base + args.size() + 1 >= cx.stack_limit) cx.stack_overflow();
  *cx.sp++ = f;
  for (Node* a : args) {
    Value v = a->eval(cx, fp);
    *cx.sp++ = v;
  }
  Value r = apply_function(cx, base, static_cast<int>(args.size()), site);
  cx.sp = base;
  return r;
}

struct CallNode : Node {
  Node* function;
  std::vector<Node*> args;
  Value eval(Ctx& cx, Value* fp) const override {
    return call_with(cx, fp, function->eval(cx, fp), args, &pos);
  }
};

struct GlobalCallNode : Node {
  Symbol* symbol;
  std::vector<Node*> args;
  Value eval(Ctx& cx, Value* fp) const override {
    Value f = symbol->value;
    if (!is_function(f)) {
      f = cx.symbol_value(symbol);
      if (!is_function(f)) undefined_function(cx, symbol, pos);
    }
    return call_with(cx, fp, f, args, &pos);
  }
};

// A call to a core primitive (+ - < car ...) with a fixnum/cons fast path. It re-checks that
// the symbol still names the original primitive, so redefinition keeps working.
struct PrimitiveCallNode : Node {
  enum Op : uint8_t {
    kAdd,
    kSub,
    kMul,
    kLt,
    kGt,
    kLe,
    kGe,
    kNumEq,
    kInc,
    kDec,
    kCar,
    kCdr,
    kCons,
    kEq,
    kNot
  };
  Op op;
  Symbol* symbol;
  Value original;
  Node* a;
  Node* b = nullptr;  // null for the one-argument primitives
  Value eval(Ctx& cx, Value* fp) const override;
  Value slow(Ctx& cx, Value x, Value y) const;
};

struct WhileNode : Node {
  Node* test;
  Node* body;
  Value eval(Ctx& cx, Value* fp) const override;
};

struct BlockNode : Node {
  BindTarget token;
  Node* body;
  Value eval(Ctx& cx, Value* fp) const override;
};

struct ReturnFromNode : Node {
  VarAccess token;
  Node* value;
  Value eval(Ctx& cx, Value* fp) const override;
};

struct CatchNode : Node {
  Node* tag;
  Node* body;
  Value eval(Ctx& cx, Value* fp) const override;
};

struct UnwindProtectNode : Node {
  Node* body;
  Node* cleanup;
  Value eval(Ctx& cx, Value* fp) const override;
};

struct HandlerClause {
  Value type_spec;  // a condition-type symbol, t, or (or ...)
  bool has_var = false;
  BindTarget var;
  Node* body;
};

struct HandlerCaseNode : Node {
  Node* body;
  std::vector<HandlerClause> clauses;
  std::vector<Value> type_specs;  // the clauses' types, for has_handler
  Value eval(Ctx& cx, Value* fp) const override;
};

struct MultipleValueBindNode : Node {
  std::vector<BindTarget> vars;
  Node* form;
  Node* body;
  Value eval(Ctx& cx, Value* fp) const override;
};

struct MultipleValueListNode : Node {
  Node* form;
  Value eval(Ctx& cx, Value* fp) const override;
};

struct DestructuringBindNode : Node {
  LambdaList pattern;
  Node* value;
  Node* whole = nullptr;  // for macro lambdas: the whole form (&whole), value is its cdr
  Node* body;
  Value eval(Ctx& cx, Value* fp) const override;
};

}  // namespace arplan
