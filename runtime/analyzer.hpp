// The analyser: turns one top-level form into a Code object whose node tree has every variable
// resolved to a frame slot or closure upvalue and every macro expanded. It runs once per form.
#pragma once

#include <memory>
#include <vector>

#include "runtime/nodes.hpp"

namespace arplan {

enum SpecialForm : uint8_t {
  kNotSpecial = 0,
  kQuote,
  kIf,
  kProgn,
  kLet,
  kLetStar,
  kLambda,
  kNamedLambda,
  kMacroLambda,
  kFunction,
  kSetq,
  kBlock,
  kReturnFrom,
  kCatch,
  kUnwindProtect,
  kHandlerCase,
  kMultipleValueBind,
  kMultipleValueList,
  kDestructuringBind,
  kWhile,
  kThe,
  kLocally,
  kEvalWhen,
  kDefmacro,
  kQuasiquote,
  kDeclare,
};

struct VarInfo {
  Symbol* name;
  LambdaInfo* owner;
  uint32_t slot;
  bool captured = false;
  bool mutated = false;
  bool referenced = false;  // for block tokens: some return-from targets the block
  bool boxed() const { return captured && mutated; }
};

struct LambdaInfo {
  LambdaInfo* parent;
  CodeBody* body;
  std::vector<VarInfo*> upvals;
};

class Analyzer {
 public:
  // With `defer_bodies`, lambdas at top level (no enclosing lexical variables) are analysed
  // when first called rather than now: loading the prelude then costs little.
  explicit Analyzer(Ctx& cx, bool defer_bodies = true);
  ~Analyzer();
  Analyzer(const Analyzer&) = delete;
  Analyzer& operator=(const Analyzer&) = delete;

  Code* analyze_toplevel(Value form, const SourcePos* pos = nullptr);

 private:
  struct Scope {
    Scope* parent;
    LambdaInfo* lambda;
    std::vector<std::pair<Value, VarInfo*>> vars;    // symbol -> variable
    std::vector<std::pair<Value, VarInfo*>> blocks;  // block name -> its token variable
  };

  Node* analyze(Value form);
  Node* analyze_body(Value forms);  // an implicit progn; skips declarations
  Node* analyze_progn(Value forms);
  Node* analyze_symbol(Value form);
  Node* analyze_compound(Value form);
  Node* analyze_call(Value form);
  Node* analyze_special(uint8_t which, Value form);
  Node* analyze_let(Value form, bool sequential);
  Node* analyze_setq(Value form);
  Node* analyze_lambda(Value name, Value lambda_list, Value body, bool macro);
  Node* analyze_block(Value form);
  Node* analyze_return_from(Value form);
  Node* analyze_handler_case(Value form);
  Node* analyze_multiple_value_bind(Value form);
  Node* analyze_destructuring_bind(Value form);
  Node* analyze_defmacro(Value form);
  Node* analyze_function(Value form);
  Node* maybe_primitive(Symbol* s, Value args);
  // A global symbol macro's expansion: define-symbol-macro keeps it, in a one-element list,
  // under %symbol-macro on the symbol's plist.
  static bool symbol_macro(Symbol* s, Value* expansion);

  Value expand(Value expander, Value form);  // runs a macro's expander on form
  // The global `name` means where it appears (LispLibraries::resolve).
  Symbol* global(Symbol* name, bool macro = false) const;
  void parse_lambda_list(Value list, LambdaList& out, bool destructuring);
  void parse_param(Value spec, Param& out, bool destructuring, bool optional_like, bool is_key);
  BindTarget new_binding(Value symbol);  // a variable added to the current scope
  VarInfo* new_variable(Value symbol);
  VarAccess* lookup(Value symbol, VarAccess* out);
  uint32_t upval_index(LambdaInfo* l, VarInfo* v);
  void resolve();
  bool at_top_level() const;

  template <class T>
  T* make() {
    auto node = std::make_unique<T>();
    node->pos = pos_;
    T* raw = node.get();
    current_->body->nodes.push_back(std::move(node));
    return raw;
  }
  Node* constant(Value v);
  Node* variable_ref(const VarAccess& access);  // a VarRefNode, registered for resolution
  void keep(Value v);  // roots v for the analysis and for the Code being built
  [[noreturn]] void syntax_error(const std::string& message, Value form);
  Value expand_quasiquote(Value form, int depth);

  Ctx& cx_;
  Runtime& rt_;
  std::vector<Value> roots_;
  std::vector<std::unique_ptr<VarInfo>> vars_;
  std::vector<std::unique_ptr<LambdaInfo>> lambdas_;
  std::vector<std::unique_ptr<Scope>> scopes_;
  std::vector<VarAccess*> accesses_;
  std::vector<BindTarget*> targets_;
  std::vector<std::pair<LambdaInfo*, Code*>> codes_;
  LambdaInfo* current_ = nullptr;
  Code* current_code_ = nullptr;
  Scope* scope_ = nullptr;
  SourcePos pos_;
  size_t depth_ = 0;
  bool defer_bodies_;
};

// Analyses a deferred lambda (see Analyzer) in place; returns its body. Safe point.
CodeBody* materialize(Ctx& cx, Code* code);

}  // namespace arplan
