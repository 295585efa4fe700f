// Runtime state: the symbol table, allocation front-ends, handles, root scanning, condition
// types, and the per-context value stacks (reserved with mmap and committed lazily).
#include "runtime/runtime.hpp"

#include <algorithm>
#include <iostream>

#include "runtime/errors.hpp"
#include "runtime/eval.hpp"
#include "runtime/libraries.hpp"

namespace arplan {

std::string to_string(const SourcePos& p) {
  if (!p.known()) return "";
  return *p.file + ":" + std::to_string(p.line) + ":" + std::to_string(p.col);
}

// --- Ctx

Ctx::Ctx(Runtime& runtime, size_t stack_slots) : rt(runtime) {
  stack_base = static_cast<Value*>(rt.stack_regions.take(stack_slots * sizeof(Value), false));
  stack_limit = stack_base + stack_slots;
  sp = stack_base;
  rt.link(this);
}

Ctx::~Ctx() {
  rt.unlink(this);
  rt.stack_regions.give(stack_base, static_cast<size_t>(stack_limit - stack_base) * sizeof(Value),
                        false);
}

Value Ctx::symbol_value(Symbol* s) const {
  if (s->is_special()) {
    for (size_t i = dynamic.size(); i-- > 0;)
      if (dynamic[i].symbol == s) return dynamic[i].value;
  }
  return s->value;
}

void Ctx::set_symbol_value(Symbol* s, Value v) {
  if (s->is_special()) {
    for (size_t i = dynamic.size(); i-- > 0;)
      if (dynamic[i].symbol == s) {
        dynamic[i].value = v;
        return;
      }
  }
  s->value = v;
}

void Ctx::stack_overflow() {
  sp = stack_limit - 64 > stack_base ? stack_limit - 64 : stack_base;
  signal_error(*this, rt.sym.stack_exhausted, "stack exhausted: the Lisp value stack is full");
}

// Building the condition needs a little stack itself, so the check is suspended meanwhile;
// the margin below c_stack_low is there for exactly this.
void Ctx::c_stack_overflow() {
  uintptr_t saved = c_stack_low;
  c_stack_low = 0;
  Value condition;
  try {
    condition = make_condition(*this, Value::object(rt.sym.stack_exhausted),
                               "stack exhausted: nesting too deep (the C stack is nearly used up)");
  } catch (...) {
    c_stack_low = saved;
    throw;
  }
  c_stack_low = saved;
  throw_condition(*this, condition);
}

// --- Handle

Handle::Handle(Runtime& rt, Value v) : rt_(&rt), slot_(rt.handle_acquire(v)) {}
Handle::Handle(const Handle& o) : rt_(o.rt_), slot_(o.slot_) {
  if (rt_) rt_->handle_retain(slot_);
}
Handle& Handle::operator=(const Handle& o) {
  if (this == &o) return *this;
  if (o.rt_) o.rt_->handle_retain(o.slot_);
  release();
  rt_ = o.rt_;
  slot_ = o.slot_;
  return *this;
}
Handle& Handle::operator=(Handle&& o) noexcept {
  if (this == &o) return *this;
  release();
  rt_ = o.rt_;
  slot_ = o.slot_;
  o.rt_ = nullptr;
  return *this;
}
Value Handle::get() const { return rt_ ? rt_->handle_value(slot_) : Value::nil(); }
void Handle::set(Value v) {
  if (rt_) rt_->handle_value(slot_) = v;
}
void Handle::release() {
  if (rt_) rt_->handle_release(slot_);
  rt_ = nullptr;
}

uint32_t Runtime::handle_acquire(Value v) {
  uint32_t slot;
  if (!handle_free_.empty()) {
    slot = handle_free_.back();
    handle_free_.pop_back();
    handle_values_[slot] = v;
    handle_refs_[slot] = 1;
  } else {
    slot = static_cast<uint32_t>(handle_values_.size());
    handle_values_.push_back(v);
    handle_refs_.push_back(1);
  }
  return slot;
}

void Runtime::handle_release(uint32_t slot) {
  if (--handle_refs_[slot] == 0) {
    handle_values_[slot] = Value::nil();
    handle_free_.push_back(slot);
  }
}

// --- Runtime

Runtime::Runtime(Limits lim) : limits(lim), output(&std::cout), errors(&std::cerr) {
  libraries_ = std::make_unique<LispLibraries>(*this);
  main_ = std::make_unique<Ctx>(*this, size_t{64} << 20);
  auto s = [this](const char* n) { return intern(n); };
  sym.t = s("t");
  sym.t->value = Value::object(sym.t);
  sym.t->flags |= Symbol::kConstant;
  sym.quote = s("quote");
  sym.function = s("function");
  sym.lambda = s("lambda");
  sym.quasiquote = s("quasiquote");
  sym.unquote = s("unquote");
  sym.unquote_splicing = s("unquote-splicing");
  sym.and_optional = s("&optional");
  sym.and_rest = s("&rest");
  sym.and_key = s("&key");
  sym.and_body = s("&body");
  sym.and_aux = s("&aux");
  sym.and_allow_other_keys = s("&allow-other-keys");
  sym.standard_output = s("*standard-output*");
  sym.error_output = s("*error-output*");
  sym.print_escape = s("*print-escape*");
  sym.declare = s("declare");

  auto cond = [&](Symbol*& slot, const char* name, std::vector<Symbol*> parents) {
    slot = s(name);
    define_condition_type(slot, std::move(parents));
  };
  cond(sym.condition, "condition", {});
  cond(sym.serious_condition, "serious-condition", {sym.condition});
  cond(sym.warning, "warning", {sym.condition});
  cond(sym.simple_condition, "simple-condition", {sym.condition});
  cond(sym.error, "error", {sym.serious_condition});
  Symbol* simple_warning;
  cond(simple_warning, "simple-warning", {sym.simple_condition, sym.warning});
  cond(sym.simple_error, "simple-error", {sym.simple_condition, sym.error});
  cond(sym.type_error, "type-error", {sym.error});
  cond(sym.program_error, "program-error", {sym.error});
  cond(sym.cell_error, "cell-error", {sym.error});
  cond(sym.unbound_variable, "unbound-variable", {sym.cell_error});
  cond(sym.undefined_function, "undefined-function", {sym.cell_error});
  cond(sym.arithmetic_error, "arithmetic-error", {sym.error});
  cond(sym.division_by_zero, "division-by-zero", {sym.arithmetic_error});
  cond(sym.control_error, "control-error", {sym.error});
  cond(sym.stack_exhausted, "stack-exhausted", {sym.serious_condition, sym.error});
  cond(sym.parse_error, "parse-error", {sym.error});
  cond(sym.reader_error, "reader-error", {sym.parse_error});
  cond(sym.end_of_file, "end-of-file", {sym.error});
  cond(sym.file_error, "file-error", {sym.error});
  cond(sym.step_budget_exhausted, "step-budget-exhausted", {sym.error});
  cond(sym.heap_exhausted, "heap-exhausted", {sym.error});
  cond(sym.interrupted, "interrupted", {sym.serious_condition});

  install_evaluator(*this);
}

void Runtime::defer_library(std::string name, std::function<void(Ctx&)> load) {
  libraries_->defer(std::move(name), std::move(load));
  deferred_pending_ = true;
}

bool Runtime::load_deferred_now(Ctx& cx) {
  deferred_pending_ = false;  // first: the library's own definitions must not load it again
  return libraries_->load_pending(cx);
}

Runtime::~Runtime() {
  main_stack_state.reset();
  main_.reset();
}

// Keywords are keyed ":name" in the table but named "name", as (symbol-name :test) is "test".
Symbol* Runtime::intern(std::string_view name) {
  if (name.size() > 1 && name[0] == ':') return keyword(name).as<Symbol>();
  auto it = symbols_.find(std::string(name));
  if (it != symbols_.end()) return it->second;
  auto* sym_obj = heap_.make<Symbol>(Type::Symbol);
  sym_obj->name = std::string(name);
  sym_obj->flags |= Symbol::kInterned;
  symbols_.emplace(sym_obj->name, sym_obj);
  return sym_obj;
}

Value Runtime::keyword(std::string_view name) {
  if (!name.empty() && name[0] == ':') name.remove_prefix(1);
  std::string key = ":" + std::string(name);
  auto it = symbols_.find(key);
  if (it != symbols_.end()) return Value::object(it->second);
  auto* sym_obj = heap_.make<Symbol>(Type::Symbol);
  sym_obj->name = std::string(name);
  sym_obj->flags |= Symbol::kInterned | Symbol::kKeyword | Symbol::kConstant;
  sym_obj->value = Value::object(sym_obj);
  symbols_.emplace(key, sym_obj);
  return Value::object(sym_obj);
}

Value Runtime::make_symbol(std::string_view name) {
  auto* s = heap_.make<Symbol>(Type::Symbol);
  s->name = std::string(name);
  return Value::object(s);
}

void Runtime::define_global(std::string_view name, Value v) { intern(name)->value = v; }

void Runtime::define_special(std::string_view name, Value v) {
  Symbol* s = intern(name);
  s->flags |= Symbol::kSpecial;
  s->value = v;
}

Value Runtime::make_native(Value name, NativeFn fn, Arity arity, const char* doc,
                           NativeAccess access) {
  auto* n = heap_.make<Native>(Type::Native);
  n->fn = fn;
  n->access = access;
  n->name = name;
  n->min_args = static_cast<int16_t>(arity.min);
  n->max_args = static_cast<int16_t>(arity.max);
  n->doc = doc;
  return Value::object(n);
}

Value Runtime::define_native(std::string_view name, NativeFn fn, Arity arity, const char* doc,
                             NativeAccess access) {
  Symbol* s = intern(name);
  Value n = make_native(Value::object(s), fn, arity, doc, access);
  s->value = n;
  return n;
}

Value Runtime::cons(Value car, Value cdr) {
  auto* c = heap_.make<Cons>(Type::Cons);
  c->car = car;
  c->cdr = cdr;
  return Value::object(c);
}

Value Runtime::make_string(std::string_view str) {
  auto* s = heap_.make<String>(Type::String);
  s->data.assign(str);
  heap_.note_external(str.size());
  return Value::object(s);
}

Value Runtime::make_float(double d) {
  auto* f = heap_.make<Float>(Type::Float);
  f->value = d;
  return Value::object(f);
}

Value Runtime::make_vector(size_t n, Value fill) {
  auto* v = heap_.make<Vector>(Type::Vector);
  v->items.assign(n, fill);
  heap_.note_external(n * sizeof(Value));
  return Value::object(v);
}

Value Runtime::make_hash_table(HashTest test) {
  return Value::object(heap_.make<HashTable>(Type::HashTable, test));
}

Value Runtime::make_box(Value v) {
  auto* b = heap_.make<Box>(Type::Box);
  b->value = v;
  return Value::object(b);
}

Value Runtime::make_foreign(const ForeignClass* cls, void* data) {
  auto* f = heap_.make<Foreign>(Type::Foreign);
  f->cls = cls;
  f->data = data;
  return Value::object(f);
}

Value Runtime::make_integer(Ctx& cx, int64_t n) {
  if (!fits_fixnum(n)) signal_error(cx, sym.arithmetic_error, "integer overflow");
  return Value::fixnum(n);
}

void Runtime::reserve(Ctx& cx, size_t bytes) {
  charge_step(cx, bytes / 16);  // bulk work counts against the step budget too
  heap_.set_cap(limits.heap_cap);
  if (heap_.over_cap(bytes) || (limits.heap_cap && bytes > limits.heap_cap))
    signal_error(cx, sym.heap_exhausted,
                 "heap exhausted: allocating " + std::to_string(bytes >> 20) +
                     " MiB would pass the heap cap of " + std::to_string(limits.heap_cap >> 20) +
                     " MiB");
}

Value Runtime::list(std::initializer_list<Value> items) {
  Value result;
  for (auto it = items.end(); it != items.begin();) result = cons(*--it, result);
  return result;
}

void Runtime::remove_root_set(std::vector<Value>* roots) {
  for (size_t i = root_sets_.size(); i-- > 0;)
    if (root_sets_[i] == roots) {
      root_sets_.erase(root_sets_.begin() + static_cast<long>(i));
      return;
    }
}

void Runtime::link(Ctx* cx) {
  cx->next_live = live_;
  if (live_) live_->prev_live = cx;
  live_ = cx;
}

void Runtime::unlink(Ctx* cx) {
  if (cx->prev_live) cx->prev_live->next_live = cx->next_live;
  if (cx->next_live) cx->next_live->prev_live = cx->prev_live;
  if (live_ == cx) live_ = cx->next_live;
}

void Runtime::mark_roots(Marker& m) {
  for (auto& [name, s] : symbols_) m.mark(s);
  for (auto* set : root_sets_)
    for (Value v : *set) m.mark(v);
  for (Value v : handle_values_) m.mark(v);
  for (Ctx* cx = live_; cx; cx = cx->next_live) {
    for (Value* p = cx->stack_base; p < cx->sp; ++p) m.mark(*p);
    for (auto& b : cx->dynamic) {
      m.mark(b.symbol);
      m.mark(b.value);
    }
    for (auto& f : cx->frames) m.mark(f.fn);
    for (auto* specs : cx->handlers)
      for (Value v : *specs) m.mark(v);
    for (int i = 0; i < cx->mv_count && i < kMaxMultipleValues; ++i) m.mark(cx->mv[i]);
  }
}

void Runtime::collect(Ctx& cx) {
  heap_.set_cap(limits.heap_cap);
  heap_.collect([this](Marker& m) { mark_roots(m); },
                [this] {
                  for (auto it = positions_.begin(); it != positions_.end();) {
                    auto* o = reinterpret_cast<Object*>(it->first);
                    it = o->marked ? std::next(it) : positions_.erase(it);
                  }
                });
  if (limits.heap_cap && heap_.live_bytes() > limits.heap_cap)
    signal_error(cx, sym.heap_exhausted,
                 "heap exhausted: " + std::to_string(heap_.live_bytes() >> 20) +
                     " MiB live exceeds the heap cap of " + std::to_string(limits.heap_cap >> 20) +
                     " MiB");
}

const SourcePos* Runtime::position_of(Value form) const {
  auto it = positions_.find(form.bits());
  return it == positions_.end() ? nullptr : &it->second;
}

const std::string* Runtime::intern_file_name(std::string_view name) {
  for (auto& f : file_names_)
    if (f == name) return &f;
  return &file_names_.emplace_back(name);
}

void Runtime::define_condition_type(Symbol* name, std::vector<Symbol*> parents) {
  condition_parents_[name] = std::move(parents);
}

std::vector<Symbol*> Runtime::condition_lineage(Symbol* type) const {
  std::vector<Symbol*> out{type};
  for (size_t i = 0; i < out.size(); ++i) {
    auto it = condition_parents_.find(out[i]);
    if (it == condition_parents_.end()) continue;
    for (Symbol* p : it->second)
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

bool Runtime::condition_type_p(Value name) const {
  return name.is(Type::Symbol) && condition_parents_.count(name.as<Symbol>());
}

bool Runtime::subtype_of(Value type, Value ancestor) const {
  if (type == ancestor) return true;
  if (ancestor == Value::object(sym.t)) return true;
  if (!type.is(Type::Symbol)) return false;
  auto it = condition_parents_.find(type.as<Symbol>());
  if (it == condition_parents_.end()) return false;
  for (Symbol* p : it->second)
    if (subtype_of(Value::object(p), ancestor)) return true;
  return false;
}

// --- helpers for natives

std::string_view symbol_name(Value v) {
  if (v.is_nil()) return "nil";
  if (v.is(Type::Symbol)) return v.as<Symbol>()->name;
  return {};
}

double as_double(Ctx& cx, Value v) {
  if (v.is_fixnum()) return static_cast<double>(v.as_fixnum());
  if (v.is(Type::Float)) return v.as<Float>()->value;
  type_error(cx, v, "a number");
}

size_t list_length(Ctx& cx, Value list) {
  size_t n = 0;
  Value fast = list, slow = list;
  for (;;) {
    for (int i = 0; i < 2; ++i) {
      if (fast.is_nil()) return n;
      if (!fast.is_cons()) type_error(cx, list, "a proper list");
      fast = fast.as<Cons>()->cdr;
      ++n;
    }
    slow = slow.as<Cons>()->cdr;
    if (fast == slow && !fast.is_nil()) type_error(cx, list, "a non-circular list");
  }
}

std::vector<Value> list_to_vector(Ctx& cx, Value list) {
  std::vector<Value> out;
  out.reserve(list_length(cx, list));
  for (Value p = list; p.is_cons(); p = p.as<Cons>()->cdr) out.push_back(p.as<Cons>()->car);
  return out;
}

Value vector_to_list(Runtime& rt, const Value* items, size_t n) {
  Value result;
  for (size_t i = n; i-- > 0;) result = rt.cons(items[i], result);
  return result;
}

}  // namespace arplan
