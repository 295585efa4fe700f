// The special forms: each is checked for shape once and becomes its dedicated node. Lambda
// lists (ordinary and destructuring) and quasiquote expansion are here too.
#include "runtime/analyzer.hpp"
#include "runtime/eval.hpp"
#include "runtime/node_types.hpp"

namespace arplan {

namespace {
size_t count(Value list) {
  size_t n = 0;
  for (; list.is_cons(); list = cdr(list)) ++n;
  return n;
}
Value nth(Value list, size_t i) {
  while (i-- > 0) list = cdr(list);
  return car(list);
}
Value nthcdr(Value list, size_t i) {
  while (i-- > 0) list = cdr(list);
  return list;
}

void register_targets(std::vector<BindTarget*>& out, LambdaList& ll);
void register_param(std::vector<BindTarget*>& out, Param& p) {
  out.push_back(&p.target);
  if (p.has_supplied) out.push_back(&p.supplied);
  if (p.sub) register_targets(out, *p.sub);
}
void register_targets(std::vector<BindTarget*>& out, LambdaList& ll) {
  for (auto* group : {&ll.required, &ll.optional, &ll.keys, &ll.aux})
    for (Param& p : *group) register_param(out, p);
  if (ll.has_rest) register_param(out, ll.rest);
  if (ll.has_whole) register_param(out, ll.whole);
}
}  // namespace

Node* Analyzer::analyze_special(uint8_t which, Value form) {
  size_t n = count(form);
  Value args = cdr(form);
  auto need = [&](size_t lo, size_t hi, const char* shape) {
    if (n < lo || n > hi) syntax_error(std::string("malformed ") + shape, form);
  };
  switch (which) {
    case kQuote:
      need(2, 2, "quote: expected (quote object)");
      return constant(car(args));
    case kIf: {
      need(3, 4, "if: expected (if test then [else])");
      auto* node = make<IfNode>();
      node->test = analyze(nth(form, 1));
      node->then = analyze(nth(form, 2));
      node->otherwise = n == 4 ? analyze(nth(form, 3)) : constant(Value::nil());
      return node;
    }
    case kProgn:
    case kLocally:
      return analyze_body(args);
    case kEvalWhen:
      need(2, SIZE_MAX, "eval-when: expected (eval-when (situations) body...)");
      return analyze_progn(cdr(args));
    case kLet:
    case kLetStar:
      return analyze_let(form, which == kLetStar);
    case kLambda:
      need(2, SIZE_MAX, "lambda: expected (lambda lambda-list body...)");
      return analyze_lambda(Value::nil(), car(args), cdr(args), false);
    case kNamedLambda:
      need(3, SIZE_MAX, "%named-lambda: expected (%named-lambda name lambda-list body...)");
      return analyze_lambda(car(args), nth(form, 2), nthcdr(form, 3), false);
    case kMacroLambda:
      need(3, SIZE_MAX, "%macro-lambda: expected (%macro-lambda name lambda-list body...)");
      return analyze_lambda(car(args), nth(form, 2), nthcdr(form, 3), true);
    case kFunction:
      need(2, 2, "function: expected (function name) or (function (lambda ...))");
      return analyze_function(car(args));
    case kSetq:
      return analyze_setq(form);
    case kBlock:
      return analyze_block(form);
    case kReturnFrom:
      return analyze_return_from(form);
    case kCatch: {
      need(2, SIZE_MAX, "catch: expected (catch tag body...)");
      auto* node = make<CatchNode>();
      node->tag = analyze(car(args));
      node->body = analyze_progn(cdr(args));
      return node;
    }
    case kUnwindProtect: {
      need(2, SIZE_MAX, "unwind-protect: expected (unwind-protect form cleanup...)");
      auto* node = make<UnwindProtectNode>();
      node->body = analyze(car(args));
      node->cleanup = analyze_progn(cdr(args));
      return node;
    }
    case kHandlerCase:
      return analyze_handler_case(form);
    case kMultipleValueBind:
      return analyze_multiple_value_bind(form);
    case kMultipleValueList: {
      need(2, 2, "multiple-value-list: expected (multiple-value-list form)");
      auto* node = make<MultipleValueListNode>();
      node->form = analyze(car(args));
      return node;
    }
    case kDestructuringBind:
      return analyze_destructuring_bind(form);
    case kWhile: {
      need(2, SIZE_MAX, "%while: expected (%while test body...)");
      auto* node = make<WhileNode>();
      node->test = analyze(car(args));
      node->body = analyze_progn(cdr(args));
      return node;
    }
    case kThe:
      need(3, 3, "the: expected (the type form)");
      return analyze(nth(form, 2));
    case kDefmacro:
      return analyze_defmacro(form);
    case kQuasiquote: {
      need(2, 2, "quasiquote: expected `form");
      Value expansion = expand_quasiquote(car(args), 1);
      keep(expansion);
      return analyze(expansion);
    }
    case kDeclare:
      return constant(Value::nil());
    default:
      syntax_error("unknown special form", form);
  }
}

Node* Analyzer::analyze_function(Value name) {
  if (name.is_cons() && car(name) == Value::object(rt_.sym.lambda))
    return analyze_lambda(Value::nil(), car(cdr(name)), cdr(cdr(name)), false);
  if (!name.is(Type::Symbol)) syntax_error("function: expected a symbol or a lambda", name);
  VarAccess access;
  if (lookup(name, &access)) return variable_ref(access);
  auto* node = make<FunctionRefNode>();
  node->symbol = global(name.as<Symbol>());
  return node;
}

Node* Analyzer::analyze_let(Value form, bool sequential) {
  if (count(form) < 2 || !car(cdr(form)).is_list())
    syntax_error(sequential ? "malformed let*: expected (let* ((var init)...) body...)"
                            : "malformed let: expected (let ((var init)...) body...)",
                 form);
  auto* node = make<LetNode>();
  node->sequential = sequential;
  scopes_.push_back(std::make_unique<Scope>(Scope{scope_, current_, {}, {}}));
  Scope* inner = scopes_.back().get();
  // let* inits see the bindings made so far; let inits see only the outer scope.
  Scope* outer = scope_;
  if (sequential) scope_ = inner;
  std::vector<std::pair<Value, Node*>> parsed;
  for (Value p = car(cdr(form)); p.is_cons(); p = cdr(p)) {
    Value spec = car(p);
    Value name = spec.is_cons() ? car(spec) : spec;
    if (spec.is_cons() && count(spec) > 2) syntax_error("malformed let binding", spec);
    Node* init = spec.is_cons() && cdr(spec).is_cons() ? analyze(car(cdr(spec))) : constant({});
    if (sequential)
      node->bindings.push_back({new_binding(name), init});
    else
      parsed.push_back({name, init});
  }
  scope_ = inner;
  for (auto& [name, init] : parsed) node->bindings.push_back({new_binding(name), init});
  for (auto& b : node->bindings) {
    targets_.push_back(&b.first);
    if (b.first.special) node->binds_specials = true;
  }
  node->body = analyze_body(cdr(cdr(form)));
  scope_ = outer;
  return node;
}

Node* Analyzer::analyze_setq(Value form) {
  size_t n = count(form);
  if (n % 2 == 0) syntax_error("malformed setq: expected (setq var value ...)", form);
  if (n == 1) return constant(Value::nil());
  std::vector<Node*> sets;
  for (Value p = cdr(form); p.is_cons(); p = cdr(cdr(p))) {
    Value name = car(p);
    if (!name.is(Type::Symbol)) syntax_error("setq: not a variable name", name);
    auto* s = name.as<Symbol>();
    VarAccess access;
    if (lookup(name, &access)) {
      access.var->mutated = true;
      auto* set = make<VarSetNode>();
      set->access = access;
      accesses_.push_back(&set->access);
      set->value = analyze(car(cdr(p)));
      sets.push_back(set);
    } else if (Value expansion; symbol_macro(s, &expansion)) {
      // Setting a symbol macro sets the place it stands for.
      Value store = rt_.list({Value::object(rt_.intern("setf")), expansion, car(cdr(p))});
      keep(store);
      sets.push_back(analyze(store));
    } else {
      if (s->is_constant()) syntax_error("setq: cannot assign to the constant", name);
      auto* set = make<GlobalSetNode>();
      set->symbol = s;
      set->value = analyze(car(cdr(p)));
      sets.push_back(set);
    }
  }
  if (sets.size() == 1) return sets[0];
  auto* progn = make<PrognNode>();
  progn->forms = std::move(sets);
  return progn;
}

Node* Analyzer::analyze_lambda(Value name, Value lambda_list, Value body, bool macro) {
  auto* code = rt_.heap().make<Code>(Type::Code);
  code->body = new CodeBody();
  code->name = name;
  Value code_value = Value::object(code);
  keep(code_value);  // the enclosing Code keeps the inner one alive
  auto* node = make<LambdaNode>();
  node->code = code;
  if (defer_bodies_ && at_top_level()) {
    Value form = rt_.cons(Value::object(rt_.intern(macro ? "%macro-lambda" : "%named-lambda")),
                          rt_.cons(name, rt_.cons(lambda_list, body)));
    roots_.push_back(form);
    code->constants.push_back(form);
    code->body->pos = pos_;
    return node;
  }

  LambdaInfo* outer_lambda = current_;
  Code* outer_code = current_code_;
  Scope* outer_scope = scope_;
  lambdas_.push_back(std::make_unique<LambdaInfo>(LambdaInfo{current_, code->body, {}}));
  current_ = lambdas_.back().get();
  current_code_ = code;
  scopes_.push_back(std::make_unique<Scope>(Scope{scope_, current_, {}, {}}));
  scope_ = scopes_.back().get();
  code->body->pos = pos_;
  if (macro) {
    // A macro function takes the whole form and destructures its cdr against the lambda list.
    Value form_var = rt_.make_symbol("form");
    keep(form_var);
    Param whole;
    whole.target = new_binding(form_var);
    code->body->params.required.push_back(std::move(whole));
    targets_.push_back(&code->body->params.required.back().target);
    auto* bind = make<DestructuringBindNode>();
    VarAccess access;
    lookup(form_var, &access);
    Node* whole_ref = variable_ref(access);
    bind->whole = whole_ref;
    auto* rest = make<GlobalCallNode>();
    rest->symbol = rt_.intern("cdr");
    rest->args.push_back(whole_ref);
    bind->value = rest;
    parse_lambda_list(lambda_list, bind->pattern, true);
    register_targets(targets_, bind->pattern);
    Value forms = body;
    if (forms.is_cons() && car(forms).is(Type::String) && cdr(forms).is_cons()) forms = cdr(forms);
    bind->body = analyze_body(forms);
    code->body->body = bind;
  } else {
    parse_lambda_list(lambda_list, code->body->params, false);
    register_targets(targets_, code->body->params);
    Value forms = body;
    if (forms.is_cons() && car(forms).is(Type::String) && cdr(forms).is_cons()) forms = cdr(forms);
    code->body->body = analyze_body(forms);
  }
  codes_.push_back({current_, code});
  current_ = outer_lambda;
  current_code_ = outer_code;
  scope_ = outer_scope;
  return node;
}

void Analyzer::parse_param(Value spec, Param& out, bool destructuring, bool optional_like,
                           bool is_key) {
  Value var = spec;
  Value init;
  Value supplied;
  bool has_init = false;
  if (spec.is_cons() && (optional_like || is_key)) {
    var = car(spec);
    if (cdr(spec).is_cons()) {
      init = car(cdr(spec));
      has_init = true;
      if (cdr(cdr(spec)).is_cons()) supplied = car(cdr(cdr(spec)));
    }
  }
  if (is_key) {
    if (var.is_cons()) {
      out.keyword = car(var);
      var = car(cdr(var));
    } else {
      out.keyword = rt_.keyword(symbol_name(var));
    }
  }
  if (has_init) out.init = analyze(init);
  if (var.is_cons() && destructuring) {
    out.sub = std::make_unique<LambdaList>();
    parse_lambda_list(var, *out.sub, true);
  } else {
    out.target = new_binding(var);
  }
  if (!supplied.is_nil()) {
    out.has_supplied = true;
    out.supplied = new_binding(supplied);
  }
}

void Analyzer::parse_lambda_list(Value list, LambdaList& out, bool destructuring) {
  enum { Required, Optional, Rest, Key, Aux, Whole } state = Required;
  Value p = list;
  bool rest_seen = false;
  for (; p.is_cons(); p = cdr(p)) {
    Value item = car(p);
    auto* s = item.is(Type::Symbol) ? item.as<Symbol>() : nullptr;
    if (s == rt_.sym.and_optional) {
      state = Optional;
    } else if (s == rt_.sym.and_rest || s == rt_.sym.and_body) {
      state = Rest;
    } else if (s == rt_.sym.and_key) {
      state = Key;
      out.has_keys = true;
    } else if (s == rt_.sym.and_allow_other_keys) {
      out.allow_other_keys = true;
    } else if (s == rt_.sym.and_aux) {
      state = Aux;
    } else if (s && s->name == "&whole" && destructuring) {
      state = Whole;
    } else if (s && s->name == "&environment") {
      p = cdr(p);  // no environments here: the variable is ignored
    } else if (!item.is(Type::Symbol) &&
               !(item.is_cons() && (destructuring || state != Required))) {
      syntax_error("malformed lambda list", list);
    } else {
      switch (state) {
        case Required: {
          Param param;
          parse_param(item, param, destructuring, false, false);
          out.required.push_back(std::move(param));
          break;
        }
        case Optional: {
          Param param;
          parse_param(item, param, destructuring, true, false);
          out.optional.push_back(std::move(param));
          break;
        }
        case Rest:
          if (rest_seen) syntax_error("lambda list has two &rest variables", list);
          rest_seen = true;
          out.has_rest = true;
          parse_param(item, out.rest, destructuring, false, false);
          break;
        case Key: {
          Param param;
          parse_param(item, param, destructuring, false, true);
          out.keys.push_back(std::move(param));
          break;
        }
        case Aux: {
          Param param;
          parse_param(item, param, destructuring, true, false);
          out.aux.push_back(std::move(param));
          break;
        }
        case Whole:
          out.has_whole = true;
          parse_param(item, out.whole, destructuring, false, false);
          state = Required;
          break;
      }
    }
  }
  if (!p.is_nil()) {
    if (!destructuring || !p.is(Type::Symbol)) syntax_error("malformed lambda list", list);
    out.has_rest = true;  // (a b . rest)
    parse_param(p, out.rest, destructuring, false, false);
  }
}

Node* Analyzer::analyze_block(Value form) {
  if (count(form) < 2 || !car(cdr(form)).is_symbol())
    syntax_error("malformed block: expected (block name body...)", form);
  auto* node = make<BlockNode>();
  scopes_.push_back(std::make_unique<Scope>(Scope{scope_, current_, {}, {}}));
  scope_ = scopes_.back().get();
  Value token_name = rt_.make_symbol("block");
  keep(token_name);
  node->token = new_binding(token_name);
  targets_.push_back(&node->token);
  scope_->blocks.push_back({car(cdr(form)), node->token.var});
  node->body = analyze_progn(cdr(cdr(form)));
  scope_ = scope_->parent;
  // Most blocks (every defun has one) are never returned from: run their body directly.
  return node->token.var->referenced ? node : node->body;
}

Node* Analyzer::analyze_return_from(Value form) {
  size_t n = count(form);
  if (n < 2 || n > 3)
    syntax_error("malformed return-from: expected (return-from name [value])", form);
  Value name = car(cdr(form));
  for (Scope* s = scope_; s; s = s->parent) {
    for (auto& [block_name, token] : s->blocks) {
      if (!(block_name == name)) continue;
      auto* node = make<ReturnFromNode>();
      token->referenced = true;
      node->token.var = token;
      node->token.from = current_;
      if (token->owner != current_) {
        token->captured = true;
        for (LambdaInfo* l = current_; l != token->owner; l = l->parent) upval_index(l, token);
      }
      accesses_.push_back(&node->token);
      node->value = n == 3 ? analyze(nth(form, 2)) : constant(Value::nil());
      return node;
    }
  }
  syntax_error("return-from: no block named " + std::string(symbol_name(name)) + " is visible",
               form);
}

Node* Analyzer::analyze_handler_case(Value form) {
  if (count(form) < 2)
    syntax_error("malformed handler-case: expected (handler-case form clauses...)", form);
  auto* node = make<HandlerCaseNode>();
  node->body = analyze(car(cdr(form)));
  for (Value p = cdr(cdr(form)); p.is_cons(); p = cdr(p)) {
    Value clause = car(p);
    if (!clause.is_cons() || !car(cdr(clause)).is_list())
      syntax_error("malformed handler-case clause: expected (type ([var]) body...)", clause);
    HandlerClause hc;
    hc.type_spec = car(clause);
    keep(hc.type_spec);
    scopes_.push_back(std::make_unique<Scope>(Scope{scope_, current_, {}, {}}));
    scope_ = scopes_.back().get();
    Value vars = car(cdr(clause));
    if (vars.is_cons()) {
      hc.has_var = true;
      hc.var = new_binding(car(vars));
    }
    hc.body = analyze_body(cdr(cdr(clause)));
    scope_ = scope_->parent;
    node->clauses.push_back(hc);
  }
  for (auto& c : node->clauses) {
    if (c.has_var) targets_.push_back(&c.var);
    node->type_specs.push_back(c.type_spec);
  }
  return node;
}

Node* Analyzer::analyze_multiple_value_bind(Value form) {
  if (count(form) < 3 || !car(cdr(form)).is_list())
    syntax_error(
        "malformed multiple-value-bind: expected (multiple-value-bind (vars) form body...)", form);
  auto* node = make<MultipleValueBindNode>();
  node->form = analyze(nth(form, 2));
  scopes_.push_back(std::make_unique<Scope>(Scope{scope_, current_, {}, {}}));
  scope_ = scopes_.back().get();
  for (Value p = car(cdr(form)); p.is_cons(); p = cdr(p)) node->vars.push_back(new_binding(car(p)));
  for (auto& t : node->vars) targets_.push_back(&t);
  node->body = analyze_body(nthcdr(form, 3));
  scope_ = scope_->parent;
  return node;
}

Node* Analyzer::analyze_destructuring_bind(Value form) {
  if (count(form) < 3)
    syntax_error("malformed destructuring-bind: expected (destructuring-bind pattern form body...)",
                 form);
  auto* node = make<DestructuringBindNode>();
  node->value = analyze(nth(form, 2));
  scopes_.push_back(std::make_unique<Scope>(Scope{scope_, current_, {}, {}}));
  scope_ = scopes_.back().get();
  Value pattern = car(cdr(form));
  if (pattern.is(Type::Symbol)) pattern = rt_.list({Value::object(rt_.sym.and_rest), pattern});
  keep(pattern);
  parse_lambda_list(pattern, node->pattern, true);
  register_targets(targets_, node->pattern);
  node->body = analyze_body(nthcdr(form, 3));
  scope_ = scope_->parent;
  return node;
}

// (defmacro name lambda-list body...) => (%defmacro 'name (%macro-lambda name lambda-list body...))
Node* Analyzer::analyze_defmacro(Value form) {
  if (count(form) < 3 || !car(cdr(form)).is(Type::Symbol))
    syntax_error("malformed defmacro: expected (defmacro name lambda-list body...)", form);
  Value name = car(cdr(form));
  Value lambda = rt_.cons(Value::object(rt_.intern("%macro-lambda")), cdr(form));
  keep(lambda);
  Value call = rt_.list({Value::object(rt_.intern("%defmacro")),
                         rt_.list({Value::object(rt_.sym.quote), name}), lambda});
  keep(call);
  return analyze(call);
}

// `x with unquotes becomes list/append calls. Nested quasiquotes keep inner levels quoted.
Value Analyzer::expand_quasiquote(Value form, int depth) {
  Runtime& rt = rt_;
  auto q = [&](Value v) { return rt.list({Value::object(rt.sym.quote), v}); };
  if (!form.is_cons()) {
    if (form.is(Type::Symbol) || form.is_nil()) return q(form);
    if (form.is(Type::Vector)) {
      Value items =
          vector_to_list(rt, form.as<Vector>()->items.data(), form.as<Vector>()->items.size());
      return rt.list({Value::object(rt.intern("coerce")), expand_quasiquote(items, depth),
                      q(Value::object(rt.intern("vector")))});
    }
    return form;
  }
  Value head = car(form);
  // Inside a nested quasiquote the unquote stays, with its argument expanded one level out
  // (as a list, so that ,,@x splices x's elements into the inner unquote).
  if (head == Value::object(rt.sym.unquote)) {
    if (depth == 1) return car(cdr(form));
    return rt.list({Value::object(rt.intern("%qq-append")),
                    rt.list({Value::object(rt.intern("%qq-list")), q(head)}),
                    expand_quasiquote(cdr(form), depth - 1)});
  }
  if (head == Value::object(rt.sym.quasiquote))
    return rt.list({Value::object(rt.intern("%qq-append")),
                    rt.list({Value::object(rt.intern("%qq-list")), q(head)}),
                    expand_quasiquote(cdr(form), depth + 1)});
  // Build (append part1 part2 ...), one part per element.
  std::vector<Value> parts;
  Value p = form;
  for (; p.is_cons(); p = cdr(p)) {
    Value item = car(p);
    if (item == Value::object(rt.sym.unquote) && depth == 1) {
      parts.push_back(car(cdr(p)));  // `(a . ,b)
      p = Value::nil();
      break;
    }
    if (item.is_cons() && car(item) == Value::object(rt.sym.unquote_splicing) && depth == 1) {
      parts.push_back(car(cdr(item)));
    } else if (depth == 2 && item.is_cons() && car(item) == Value::object(rt.sym.unquote) &&
               car(cdr(item)).is_cons() &&
               car(car(cdr(item))) == Value::object(rt.sym.unquote_splicing)) {
      // ,,@x inside a nested quasiquote: one ,e per element e of x.
      parts.push_back(
          rt.list({Value::object(rt.intern("%qq-unquote-each")), car(cdr(car(cdr(item))))}));
    } else {
      parts.push_back(
          rt.list({Value::object(rt.intern("%qq-list")), expand_quasiquote(item, depth)}));
    }
  }
  if (!p.is_nil()) parts.push_back(q(p));
  Value call = Value::nil();
  for (size_t i = parts.size(); i-- > 0;) call = rt.cons(parts[i], call);
  return rt.cons(Value::object(rt.intern("%qq-append")), call);
}

Value macroexpand_1(Ctx& cx, Value form, bool* expanded) {
  *expanded = false;
  if (!form.is_cons() || !car(form).is(Type::Symbol)) return form;
  Value m = car(form).as<Symbol>()->macro;
  if (!is_function(m)) return form;
  *expanded = true;
  return cx.call(m, {form});
}

}  // namespace arplan
