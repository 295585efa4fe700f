// Symbols (names, global values, property lists, gensym, intern) and types: the type
// predicates, typep and type-of. The language is a Lisp-1, so a symbol's function is its value.
#include <string>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"
#include "stdlib/registry.hpp"

namespace arplan {

namespace {

inline Value t(Ctx& cx) { return Value::object(cx.rt.sym.t); }
inline Value boolean(Ctx& cx, bool b) { return b ? t(cx) : Value::nil(); }
inline Value sym(Ctx& cx, std::string_view name) { return Value::object(cx.rt.intern(name)); }

// Symbols other than nil; nil is a symbol but not a Symbol object, and its value and plist
// are fixed.
Symbol* settable_symbol(Ctx& cx, Value v, const char* what) {
  if (v.is(Type::Symbol)) return v.as<Symbol>();
  if (v.is_nil()) signal_error(cx, cx.rt.sym.error, std::string("cannot ") + what + " nil");
  type_error(cx, v, "a symbol");
}
void check_symbol(Ctx& cx, Value v) {
  if (!v.is_symbol()) type_error(cx, v, "a symbol");
}

Value symbol_name_(Ctx& cx, const Value* a, int) {
  check_symbol(cx, a[0]);
  return cx.rt.make_string(symbol_name(a[0]));
}

Value symbol_value_(Ctx& cx, const Value* a, int) {
  check_symbol(cx, a[0]);
  if (a[0].is_nil()) return a[0];
  Value v = cx.symbol_value(a[0].as<Symbol>());
  if (v.is_unbound()) {
    signal_error(cx, cx.rt.sym.unbound_variable,
                 "unbound variable " + std::string(symbol_name(a[0])));
  }
  return v;
}

Value set_(Ctx& cx, const Value* a, int) {
  Symbol* s = settable_symbol(cx, a[0], "set the value of");
  if (s->is_constant()) {
    signal_error(cx, cx.rt.sym.error, "cannot set the constant " + s->name);
  }
  cx.set_symbol_value(s, a[1]);
  return a[1];
}

Value boundp_(Ctx& cx, const Value* a, int) {
  check_symbol(cx, a[0]);
  return boolean(cx, a[0].is_nil() || !cx.symbol_value(a[0].as<Symbol>()).is_unbound());
}

Value makunbound_(Ctx& cx, const Value* a, int) {
  Symbol* s = settable_symbol(cx, a[0], "unbind");
  if (s->is_constant()) signal_error(cx, cx.rt.sym.error, "cannot unbind the constant " + s->name);
  cx.set_symbol_value(s, Value::unbound());
  return a[0];
}

Value fboundp_(Ctx& cx, const Value* a, int) {
  check_symbol(cx, a[0]);
  if (a[0].is_nil()) return Value::nil();
  Symbol* s = a[0].as<Symbol>();
  return boolean(cx, is_function(s->value) || s->macro.truthy() || s->special_form != 0);
}

Value symbol_function_(Ctx& cx, const Value* a, int) {
  check_symbol(cx, a[0]);
  Value v = a[0].is_nil() ? Value::nil() : a[0].as<Symbol>()->value;
  if (!is_function(v)) {
    signal_error(cx, cx.rt.sym.undefined_function,
                 "undefined function " + std::string(symbol_name(a[0])));
  }
  return v;
}

Value fmakunbound_(Ctx& cx, const Value* a, int) {
  Symbol* s = settable_symbol(cx, a[0], "unbind");
  if (is_function(s->value)) s->value = Value::unbound();
  s->macro = Value::nil();
  return a[0];
}

Value gensym_(Ctx& cx, const Value* a, int n) {
  std::string prefix = "g";
  uint64_t number;
  if (n > 0 && a[0].is_fixnum()) {
    if (a[0].as_fixnum() < 0) type_error(cx, a[0], "a non-negative integer");
    number = static_cast<uint64_t>(a[0].as_fixnum());
  } else {
    if (n > 0) prefix = as_string(cx, a[0])->data;
    number = cx.rt.gensym_counter++;
  }
  return cx.rt.make_symbol(prefix + std::to_string(number));
}

Value make_symbol_(Ctx& cx, const Value* a, int) {
  return cx.rt.make_symbol(as_string(cx, a[0])->data);
}

// Packages are not modelled: the optional package argument only tells keywords apart.
bool keyword_package(Value package) {
  std::string_view name = package.is(Type::String) ? std::string_view(package.as<String>()->data)
                                                   : symbol_name(package);
  return name == "keyword" || name == "KEYWORD";
}

Value intern_(Ctx& cx, const Value* a, int n) {
  const std::string& name = as_string(cx, a[0])->data;
  bool keyword = n > 1 && keyword_package(a[1]);
  std::string key = keyword ? ":" + name : name;
  bool existed = cx.rt.symbol_table().count(key) > 0 || (!keyword && name == "nil");
  Value s = keyword ? cx.rt.keyword(name) : name == "nil" ? Value::nil() : sym(cx, name);
  cx.mv[0] = s;
  cx.mv[1] = existed ? cx.rt.keyword(keyword ? "external" : "internal") : Value::nil();
  cx.mv_count = 2;
  return s;
}

Value find_symbol_(Ctx& cx, const Value* a, int n) {
  const std::string& name = as_string(cx, a[0])->data;
  bool keyword = n > 1 && keyword_package(a[1]);
  const auto& table = cx.rt.symbol_table();
  auto it = table.find(keyword ? ":" + name : name);
  Value s, status;
  if (it != table.end()) {
    s = Value::object(it->second);
    status = cx.rt.keyword(keyword ? "external" : "internal");
  } else if (!keyword && name == "nil") {
    status = cx.rt.keyword("internal");
  }
  cx.mv[0] = s;
  cx.mv[1] = status;
  cx.mv_count = 2;
  return s;
}

Value keywordp_(Ctx& cx, const Value* a, int) {
  return boolean(cx, a[0].is(Type::Symbol) && a[0].as<Symbol>()->is_keyword());
}

// --- property lists
Value plist_find(Value plist, Value indicator) {
  for (Value p = plist; p.is_cons() && cdr(p).is_cons(); p = cdr(cdr(p))) {
    if (car(p) == indicator) return p;
  }
  return Value::nil();
}
Value get_(Ctx& cx, const Value* a, int n) {
  check_symbol(cx, a[0]);
  Value plist = a[0].is_nil() ? Value::nil() : a[0].as<Symbol>()->plist;
  Value cell = plist_find(plist, a[1]);
  if (cell.is_nil()) return n > 2 ? a[2] : Value::nil();
  return car(cdr(cell));
}
Value put_(Ctx& cx, const Value* a, int) {
  Symbol* s = settable_symbol(cx, a[0], "set properties of");
  Value cell = plist_find(s->plist, a[1]);
  if (cell.is_nil()) {
    s->plist = cx.rt.cons(a[1], cx.rt.cons(a[2], s->plist));
  } else {
    cdr(cell).as<Cons>()->car = a[2];
  }
  return a[2];
}
Value remprop_(Ctx& cx, const Value* a, int) {
  check_symbol(cx, a[0]);
  if (a[0].is_nil()) return Value::nil();
  Symbol* s = a[0].as<Symbol>();
  Value prev;
  for (Value p = s->plist; p.is_cons() && cdr(p).is_cons(); prev = cdr(p), p = cdr(cdr(p))) {
    if (car(p) != a[1]) continue;
    Value rest = cdr(cdr(p));
    if (prev.is_nil()) {
      s->plist = rest;
    } else {
      prev.as<Cons>()->cdr = rest;
    }
    return t(cx);
  }
  return Value::nil();
}
Value symbol_plist_(Ctx& cx, const Value* a, int) {
  check_symbol(cx, a[0]);
  return a[0].is_nil() ? Value::nil() : a[0].as<Symbol>()->plist;
}
Value set_symbol_plist_(Ctx& cx, const Value* a, int) {
  settable_symbol(cx, a[0], "set properties of")->plist = a[1];
  return a[1];
}

// --- types
template <bool (*P)(Value)>
Value predicate(Ctx& cx, const Value* a, int) {
  return boolean(cx, P(a[0]));
}
bool is_cons(Value v) { return v.is_cons(); }
bool is_list(Value v) { return v.is_list(); }
bool is_atom(Value v) { return !v.is_cons(); }
bool is_null(Value v) { return v.is_nil(); }
bool is_symbol(Value v) { return v.is_symbol(); }
bool is_number(Value v) { return v.is_number(); }
bool is_integer(Value v) { return v.is_fixnum(); }
bool is_float(Value v) { return v.is(Type::Float); }
bool is_string(Value v) { return v.is(Type::String); }
bool is_character(Value v) { return v.is_char(); }
bool is_vector(Value v) {
  return (v.is(Type::Vector) && !v.as<Vector>()->is_structure()) || v.is(Type::String);
}
bool is_simple_vector(Value v) { return v.is(Type::Vector) && !v.as<Vector>()->is_structure(); }
bool is_fn(Value v) { return is_function(v); }

bool typep(Ctx& cx, Value x, Value type);

// defstruct instances (stdlib/structures.cpp) are flagged vectors whose first item names the type.
Value struct_name(Value x) {
  if (!x.is(Type::Vector) || !x.as<Vector>()->is_structure()) return Value::unbound();
  return x.as<Vector>()->items[0];
}

bool compound_typep(Ctx& cx, Value x, Value type) {
  std::string_view head = symbol_name(car(type));
  Value args = cdr(type);
  if (head == "or" || head == "and") {
    bool is_and = head == "and";
    for (Value p = args; p.is_cons(); p = cdr(p)) {
      if (typep(cx, x, car(p)) != is_and) return !is_and;
    }
    return is_and;
  }
  if (head == "not") return !typep(cx, x, car(args));
  if (head == "member") {
    for (Value p = args; p.is_cons(); p = cdr(p)) {
      if (eql(x, car(p))) return true;
    }
    return false;
  }
  if (head == "eql") return eql(x, car(args));
  if (head == "satisfies") {
    return call1(cx, function_designator(cx, car(args)), x).truthy();
  }
  if (head == "integer" || head == "real" || head == "float" || head == "number") {
    if (!typep(cx, x, car(type))) return false;
    Value lo = car(args), hi = car(cdr(args));
    double v = as_double(cx, x);
    auto bound = [&](Value b, bool lower) {
      if (b.is_nil() || symbol_name(b) == "*") return true;
      bool exclusive = b.is_cons();
      double d = as_double(cx, exclusive ? car(b) : b);
      return lower ? (exclusive ? v > d : v >= d) : (exclusive ? v < d : v <= d);
    };
    return bound(lo, true) && bound(hi, false);
  }
  if (head == "vector" || head == "simple-vector" || head == "string" || head == "array" ||
      head == "simple-array" || head == "simple-string" || head == "cons" || head == "list") {
    return typep(cx, x, car(type));
  }
  type_error(cx, type, "a type specifier");
}

bool typep(Ctx& cx, Value x, Value type) {
  cx.check_c_stack();
  if (type.is_cons()) return compound_typep(cx, x, type);
  if (!type.is_symbol()) type_error(cx, type, "a type specifier");
  std::string_view n = symbol_name(type);
  if (n == "t") return true;
  if (n == "nil") return false;
  if (n == "null") return x.is_nil();
  if (n == "list") return x.is_list();
  if (n == "cons") return x.is_cons();
  if (n == "atom") return !x.is_cons();
  if (n == "symbol") return x.is_symbol();
  if (n == "keyword") return x.is(Type::Symbol) && x.as<Symbol>()->is_keyword();
  if (n == "boolean") return x.is_nil() || x == t(cx);
  if (n == "number" || n == "real") return x.is_number();
  if (n == "integer" || n == "fixnum" || n == "rational") return x.is_fixnum();
  if (n == "float" || n == "double-float" || n == "single-float") return x.is(Type::Float);
  if (n == "character" || n == "base-char" || n == "standard-char") return x.is_char();
  if (n == "string" || n == "simple-string" || n == "base-string") return x.is(Type::String);
  if (n == "vector" || n == "array" || n == "simple-array") return is_vector(x);
  if (n == "simple-vector") return x.is(Type::Vector);
  if (n == "sequence") return x.is_list() || is_vector(x);
  if (n == "hash-table") return x.is(Type::HashTable);
  if (n == "function" || n == "compiled-function") return is_function(x);
  if (n == "stream") return x.is(Type::Stream);
  if (x.is(Type::Condition) && cx.rt.condition_type_p(type)) {
    return cx.rt.subtype_of(x.as<Condition>()->kind, type);
  }
  if (cx.rt.condition_type_p(type)) return false;
  if (x.is(Type::Foreign) && n == x.as<Foreign>()->cls->name) return true;
  Value sname = struct_name(x);
  if (!sname.is_unbound()) return sname == type;
  return false;  // a defstruct name that this object is not
}

Value typep_(Ctx& cx, const Value* a, int) { return boolean(cx, typep(cx, a[0], a[1])); }

Value type_of_(Ctx& cx, const Value* a, int) {
  Value x = a[0];
  if (x.is_nil()) return sym(cx, "null");
  if (x.is_fixnum()) return sym(cx, "integer");
  if (x.is_char()) return sym(cx, "character");
  if (!x.is_object()) return sym(cx, "t");
  switch (x.as_object()->type) {
    case Type::Cons:
      return sym(cx, "cons");
    case Type::Symbol:
      if (x == t(cx)) return sym(cx, "boolean");
      return sym(cx, x.as<Symbol>()->is_keyword() ? "keyword" : "symbol");
    case Type::String:
      return sym(cx, "string");
    case Type::Float:
      return sym(cx, "double-float");
    case Type::Vector: {
      Value sname = struct_name(x);
      return sname.is_unbound() ? sym(cx, "vector") : sname;
    }
    case Type::HashTable:
      return sym(cx, "hash-table");
    case Type::Closure:
    case Type::Native:
      return sym(cx, "function");
    case Type::Condition:
      return x.as<Condition>()->kind;
    case Type::Stream:
      return sym(cx, "stream");
    case Type::Foreign:
      return sym(cx, x.as<Foreign>()->cls->name);
    default:
      return sym(cx, "t");
  }
}

}  // namespace

void register_symbols(Runtime& rt) {
  rt.define_native("symbol-name", symbol_name_, 1, "A symbol's name, as a string.");
  rt.define_native("symbol-value", symbol_value_, 1,
                   "A symbol's current value (dynamic binding or global); errors when unbound.");
  rt.define_native("set", set_, 2,
                   "(set SYMBOL VALUE): sets the symbol's current value; also (setf "
                   "symbol-value).");
  rt.define_native("boundp", boundp_, 1, "True when the symbol has a value.");
  rt.define_native("makunbound", makunbound_, 1, "Removes the symbol's value.");
  rt.define_native("fboundp", fboundp_, 1,
                   "True when the symbol names a function, macro or special form.");
  rt.define_native("symbol-function", symbol_function_, 1,
                   "The function a symbol names; errors when it names none.");
  rt.define_native("fdefinition", symbol_function_, 1, "The function a symbol names.");
  rt.define_native("fmakunbound", fmakunbound_, 1, "Removes the symbol's function or macro.");
  rt.define_native("gensym", gensym_, Arity(0, 1),
                   "A new uninterned symbol named PREFIX (default \"g\") plus a counter.");
  rt.define_native("make-symbol", make_symbol_, 1, "A new uninterned symbol with a name.");
  rt.define_native("intern", intern_, Arity(1, 2),
                   "The symbol with a name, created if need be; second value :internal when it "
                   "already existed. A package of \"keyword\" makes a keyword.");
  rt.define_native("find-symbol", find_symbol_, Arity(1, 2),
                   "The interned symbol with a name, or nil; second value its status.");
  rt.define_native("keywordp", keywordp_, 1, "True for a keyword.");
  rt.define_native("symbolp", predicate<is_symbol>, 1, "True for a symbol (nil included).");
  rt.define_native("get", get_, Arity(2, 3),
                   "(get SYMBOL INDICATOR &optional DEFAULT): a property of the symbol.");
  rt.define_native("%put", put_, 3, "(setf get): (%put SYMBOL INDICATOR VALUE) returns VALUE.");
  rt.define_native("remprop", remprop_, 2, "Removes a property; true if it was there.");
  rt.define_native("symbol-plist", symbol_plist_, 1, "A symbol's property list.");
  rt.define_native("%set-symbol-plist", set_symbol_plist_, 2,
                   "(setf symbol-plist): (%set-symbol-plist SYMBOL PLIST) returns PLIST.");
  rt.define_native("consp", predicate<is_cons>, 1, "True for a cons.");
  rt.define_native("listp", predicate<is_list>, 1, "True for a cons or nil.");
  rt.define_native("atom", predicate<is_atom>, 1, "True for anything but a cons.");
  rt.define_native("null", predicate<is_null>, 1, "True for nil.");
  rt.define_native("not", predicate<is_null>, 1, "True for nil (false).");
  rt.define_native("numberp", predicate<is_number>, 1, "True for a number.");
  rt.define_native("realp", predicate<is_number>, 1, "True for a real number.");
  rt.define_native("integerp", predicate<is_integer>, 1, "True for an integer.");
  rt.define_native("rationalp", predicate<is_integer>, 1, "True for a rational (an integer).");
  rt.define_native("floatp", predicate<is_float>, 1, "True for a float.");
  rt.define_native("stringp", predicate<is_string>, 1, "True for a string.");
  rt.define_native("characterp", predicate<is_character>, 1, "True for a character.");
  rt.define_native("vectorp", predicate<is_vector>, 1, "True for a vector (strings included).");
  rt.define_native("simple-vector-p", predicate<is_simple_vector>, 1,
                   "True for a general vector (not a string).");
  rt.define_native("functionp", predicate<is_fn>, 1, "True for a function.");
  rt.define_native("typep", typep_, 2,
                   "True when the object is of the type (symbols, or (or ...), (and ...), (not "
                   "...), (member ...), (eql x), (integer lo hi), (satisfies f)).");
  rt.define_native("type-of", type_of_, 1, "A symbol naming the object's type.");
}

}  // namespace arplan
