// Forms to nodes: scopes, variables, closures and calls. Special forms are in
// analyzer_forms.cpp. Variable placement (slot or box, local or upvalue) is only known when a
// whole top-level form has been seen, so accesses are recorded and resolved at the end.
#include "runtime/analyzer.hpp"

#include "runtime/libraries.hpp"
#include "runtime/node_types.hpp"
#include "runtime/printer.hpp"

namespace arplan {

void destroy_code_body(CodeBody* body) { delete body; }
NativeFn funcall_native();  // builtins_core.cpp

Analyzer::Analyzer(Ctx& cx, bool defer_bodies) : cx_(cx), rt_(cx.rt), defer_bodies_(defer_bodies) {
  rt_.add_root_set(&roots_);
}

bool Analyzer::at_top_level() const {
  if (!current_ || current_->parent) return false;
  for (Scope* s = scope_; s; s = s->parent)
    if (!s->vars.empty() || !s->blocks.empty()) return false;
  return true;
}

CodeBody* materialize(Ctx& cx, Code* code) {
  StackMark mark(cx);
  cx.push(Value::object(code));
  Value form = code->constants[0];
  SourcePos pos = code->body->pos;
  Analyzer analyzer(cx, false);
  Code* outer = analyzer.analyze_toplevel(form, &pos);
  Code* inner = static_cast<LambdaNode*>(outer->body->body)->code;
  std::swap(code->body, inner->body);
  std::swap(code->constants, inner->constants);
  return code->body;
}
Analyzer::~Analyzer() { rt_.remove_root_set(&roots_); }

void Analyzer::keep(Value v) {
  if (!v.is_object()) return;
  roots_.push_back(v);
  if (current_code_) current_code_->constants.push_back(v);
}

// The expander runs as a call from the form it expands, so that an error inside it (a macro
// of a library's, say) is reported at that form.
Value Analyzer::expand(Value expander, Value form) {
  Value* base = cx_.sp;
  cx_.push(expander);
  cx_.push(form);
  SourcePos site = pos_;
  Value expansion = apply_function(cx_, base, 1, &site);
  cx_.sp = base;
  return expansion;
}

Symbol* Analyzer::global(Symbol* name, bool macro) const {
  return rt_.libraries().resolve(pos_.file, name, macro);
}

Node* Analyzer::constant(Value v) {
  keep(v);
  auto* n = make<ConstNode>();
  n->value = v;
  n->may_call = false;
  return n;
}

Node* Analyzer::variable_ref(const VarAccess& access) {
  auto* n = make<VarRefNode>();
  n->access = access;
  accesses_.push_back(&n->access);
  return n;
}

void Analyzer::syntax_error(const std::string& message, Value form) {
  std::string shown = print_to_string(cx_, form, true);
  if (shown.size() > 120) shown = shown.substr(0, 120) + "...";
  signal_error_at(cx_, pos_, rt_.sym.program_error, message + ": " + shown);
}

Code* Analyzer::analyze_toplevel(Value form, const SourcePos* pos) {
  keep(form);
  auto* code = rt_.heap().make<Code>(Type::Code);
  code->body = new CodeBody();
  roots_.push_back(Value::object(code));
  lambdas_.push_back(std::make_unique<LambdaInfo>(LambdaInfo{nullptr, code->body, {}}));
  current_ = lambdas_.back().get();
  current_code_ = code;
  scopes_.push_back(std::make_unique<Scope>(Scope{nullptr, current_, {}, {}}));
  scope_ = scopes_.back().get();
  if (pos) pos_ = *pos;
  if (const SourcePos* p = rt_.position_of(form)) pos_ = *p;
  code->body->pos = pos_;
  code->body->body = analyze(form);
  codes_.push_back({current_, code});
  resolve();
  return code;
}

Node* Analyzer::analyze(Value form) {
  if (++depth_ > 100000) syntax_error("form nested too deeply", Value::nil());
  cx_.check_c_stack();
  SourcePos saved = pos_;
  if (form.is_cons())
    if (const SourcePos* p = rt_.position_of(form)) pos_ = *p;
  Node* n;
  if (form.is(Type::Symbol)) {
    n = analyze_symbol(form);
  } else if (form.is_cons()) {
    n = analyze_compound(form);
  } else {
    n = constant(form);
  }
  pos_ = saved;
  --depth_;
  return n;
}

Node* Analyzer::analyze_symbol(Value form) {
  auto* s = form.as<Symbol>();
  if (s->is_keyword() || s == rt_.sym.t) return constant(form);
  VarAccess access;
  if (lookup(form, &access)) return variable_ref(access);
  if (Value expansion; symbol_macro(s, &expansion)) return analyze(expansion);
  if (s->value.is_unbound()) rt_.load_deferred(cx_);
  if (s->is_constant() && !s->value.is_unbound()) return constant(s->value);
  auto* n = make<GlobalRefNode>();
  n->symbol = global(s);
  return n;
}

bool Analyzer::symbol_macro(Symbol* s, Value* expansion) {
  for (Value p = s->plist; p.is_cons() && cdr(p).is_cons(); p = cdr(cdr(p))) {
    if (car(p).is(Type::Symbol) && symbol_name(car(p)) == "%symbol-macro" &&
        car(cdr(p)).is_cons()) {
      *expansion = car(car(cdr(p)));
      return true;
    }
  }
  return false;
}

Node* Analyzer::analyze_progn(Value forms) {
  if (forms.is_nil()) return constant(Value::nil());
  if (!forms.is_cons()) syntax_error("malformed body", forms);
  if (cdr(forms).is_nil()) return analyze(car(forms));
  auto* n = make<PrognNode>();
  for (Value p = forms; p.is_cons(); p = cdr(p)) n->forms.push_back(analyze(car(p)));
  return n;
}

Node* Analyzer::analyze_body(Value forms) {
  while (forms.is_cons() && car(forms).is_cons() &&
         car(car(forms)) == Value::object(rt_.sym.declare))
    forms = cdr(forms);
  return analyze_progn(forms);
}

Node* Analyzer::analyze_compound(Value form) {
  if (!form.is_cons()) syntax_error("malformed form", form);
  {
    // Every form handed on from here is a proper, finite list.
    Value fast = form, slow = form;
    for (;;) {
      if (fast.is_nil()) break;
      if (!fast.is_cons()) syntax_error("a form must be a proper list", form);
      fast = cdr(fast);
      if (fast.is_nil()) break;
      if (!fast.is_cons()) syntax_error("a form must be a proper list", form);
      fast = cdr(fast);
      slow = cdr(slow);
      if (fast == slow) syntax_error("a form must not be circular", Value::nil());
    }
  }
  Value op = car(form);
  if (op.is(Type::Symbol)) {
    auto* s = op.as<Symbol>();
    VarAccess ignored;
    bool lexical = lookup(op, &ignored) != nullptr;
    if (!lexical && s->special_form) return analyze_special(s->special_form, form);
    if (!lexical && s->value.is_unbound() && !is_function(s->macro)) rt_.load_deferred(cx_);
    Symbol* meant = global(s, true);
    if (!lexical && is_function(meant->macro)) {
      Value expansion = expand(meant->macro, form);
      keep(expansion);
      return analyze(expansion);
    }
  }
  return analyze_call(form);
}

Node* Analyzer::analyze_call(Value form) {
  Value op = car(form);
  Value args = cdr(form);
  if (op.is(Type::Symbol)) {
    VarAccess access;
    if (!lookup(op, &access)) {
      // (funcall f args...) with the builtin funcall calls f directly, without the native hop.
      Symbol* s = op.as<Symbol>();
      if (s->name == "funcall" && args.is_cons() && s->value.is(Type::Native) &&
          s->value.as<Native>()->fn == funcall_native()) {
        auto* n = make<CallNode>();
        n->function = analyze(car(args));
        for (Value p = cdr(args); p.is_cons(); p = cdr(p)) n->args.push_back(analyze(car(p)));
        return n;
      }
      if (Node* prim = maybe_primitive(op.as<Symbol>(), args)) return prim;
      auto* n = make<GlobalCallNode>();
      n->symbol = global(op.as<Symbol>());
      for (Value p = args; p.is_cons(); p = cdr(p)) n->args.push_back(analyze(car(p)));
      return n;
    }
  } else if (!(op.is_cons() && car(op) == Value::object(rt_.sym.lambda))) {
    syntax_error("illegal function call", form);
  }
  auto* n = make<CallNode>();
  n->function = analyze(op);
  for (Value p = args; p.is_cons(); p = cdr(p)) n->args.push_back(analyze(car(p)));
  return n;
}

Node* Analyzer::maybe_primitive(Symbol* s, Value args) {
  using Op = PrimitiveCallNode::Op;
  struct Entry {
    const char* name;
    Op op;
    int arity;
  };
  static constexpr Entry kPrimitives[] = {
      {"+", Op::kAdd, 2},     {"-", Op::kSub, 2},  {"*", Op::kMul, 2},   {"<", Op::kLt, 2},
      {">", Op::kGt, 2},      {"<=", Op::kLe, 2},  {">=", Op::kGe, 2},   {"=", Op::kNumEq, 2},
      {"1+", Op::kInc, 1},    {"1-", Op::kDec, 1}, {"car", Op::kCar, 1}, {"cdr", Op::kCdr, 1},
      {"cons", Op::kCons, 2}, {"eq", Op::kEq, 2},  {"not", Op::kNot, 1}, {"null", Op::kNot, 1},
  };
  if (!s->value.is(Type::Native)) return nullptr;
  int nargs = 0;
  for (Value p = args; p.is_cons(); p = cdr(p)) ++nargs;
  for (const Entry& e : kPrimitives) {
    if (s->name != e.name || nargs != e.arity) continue;
    auto* n = make<PrimitiveCallNode>();
    n->op = e.op;
    n->symbol = s;
    n->original = s->value;
    keep(s->value);
    n->a = analyze(car(args));
    if (e.arity == 2) n->b = analyze(car(cdr(args)));
    return n;
  }
  return nullptr;
}

// --- variables and scopes

VarInfo* Analyzer::new_variable(Value symbol) {
  auto* s = symbol.as<Symbol>();
  vars_.push_back(std::make_unique<VarInfo>(VarInfo{s, current_, ++current_->body->nslots}));
  VarInfo* v = vars_.back().get();
  scope_->vars.push_back({symbol, v});
  return v;
}

BindTarget Analyzer::new_binding(Value symbol) {
  if (!symbol.is(Type::Symbol)) syntax_error("a variable name must be a symbol", symbol);
  auto* s = symbol.as<Symbol>();
  if (s->is_constant()) syntax_error("cannot bind a constant", symbol);
  BindTarget t;
  if (s->is_special()) {
    t.special = s;
    return t;
  }
  t.var = new_variable(symbol);
  t.slot = t.var->slot;
  return t;
}

uint32_t Analyzer::upval_index(LambdaInfo* l, VarInfo* v) {
  for (uint32_t i = 0; i < l->upvals.size(); ++i)
    if (l->upvals[i] == v) return i;
  l->upvals.push_back(v);
  return static_cast<uint32_t>(l->upvals.size() - 1);
}

VarAccess* Analyzer::lookup(Value symbol, VarAccess* out) {
  for (Scope* s = scope_; s; s = s->parent) {
    for (size_t i = s->vars.size(); i-- > 0;) {
      if (!(s->vars[i].first == symbol)) continue;
      VarInfo* v = s->vars[i].second;
      out->var = v;
      out->from = current_;
      if (v->owner != current_) {
        v->captured = true;
        for (LambdaInfo* l = current_; l != v->owner; l = l->parent) upval_index(l, v);
      }
      return out;
    }
  }
  return nullptr;
}

void Analyzer::resolve() {
  for (VarAccess* a : accesses_) {
    VarInfo* v = a->var;
    if (v->owner == a->from) {
      a->kind = v->boxed() ? VarAccess::LocalBoxed : VarAccess::Local;
      a->index = v->slot;
    } else {
      a->kind = v->boxed() ? VarAccess::UpvalBoxed : VarAccess::Upval;
      a->index = upval_index(a->from, v);
    }
  }
  for (BindTarget* t : targets_) {
    if (!t->var) continue;
    t->slot = t->var->slot;
    t->boxed = t->var->boxed();
  }
  for (auto& [lambda, code] : codes_) {
    CodeBody* b = lambda->body;
    b->captures.clear();
    for (VarInfo* v : lambda->upvals) {
      if (lambda->parent && v->owner == lambda->parent)
        b->captures.push_back({true, v->slot});
      else
        b->captures.push_back({false, upval_index(lambda->parent, v)});
    }
    b->nrequired = static_cast<uint32_t>(b->params.required.size());
    b->simple = b->params.simple();
    b->boxed_required.clear();
    if (b->simple)
      for (auto& p : b->params.required)
        if (p.target.boxed) b->boxed_required.push_back(p.target.slot);
  }
}

}  // namespace arplan
