// The reset of ReusableInterpreter, compiled without the fuzzer's coverage instrumentation
// (fuzz/CMakeLists.txt): its loops over the whole snapshot would otherwise cost each input
// thousands of traced comparisons and add the reset's own coverage to every input's.
#include "fuzz/reusable_interpreter.hpp"

namespace arplan::fuzz {

// Puts the interpreter back into its state after setup.
void ReusableInterpreter::reset() {
  if (changed_beyond_restore()) {
    rebuild();
    return;
  }
  restore();
  if (!layers_.reset) return;
  // A layer that runs Lisp to reset itself (on restored definitions) may change Lisp state,
  // which is restored once more; when that Lisp fails, the interpreter is made again.
  try {
    if (layers_.reset(*lisp_)) restore();
  } catch (const Error&) {
    rebuild();
  }
}

Interpreter& ReusableInterpreter::prepare(std::string_view text) {
  for (const std::string& name : stale_conditions_)
    if (mentions(text, name)) {
      rebuild();
      break;
    }
  return *lisp_;
}

void ReusableInterpreter::rebuild() {
  drop();
  ++rebuilds_;
  lisp_ = std::make_unique<Interpreter>(options_);
  if (layers_.setup) layers_.setup(*lisp_);
  snapshot();
}

void ReusableInterpreter::drop() {
  if (lisp_) lisp_->runtime().remove_root_set(&pinned_);
  symbols_.clear();
  known_.clear();
  condition_types_.clear();
  stale_conditions_.clear();
  conses_.clear();
  vectors_.clear();
  tables_.clear();
  strings_.clear();
  boxes_.clear();
  pinned_.clear();
  lisp_.reset();
}

ReusableInterpreter::~ReusableInterpreter() { drop(); }

// A changed condition type of the setup, or a layer's state, cannot be restored; a new
// condition type is noted, so that only an input that names it pays for a new interpreter.
bool ReusableInterpreter::changed_beyond_restore() {
  Runtime& rt = lisp_->runtime();
  if (layers_.observe && layers_.observe(*lisp_) != observed_) return true;
  for (const auto& [name, s] : rt.symbol_table()) {
    bool is_condition = rt.condition_type_p(Value::object(s));
    auto known = condition_types_.find(s);
    if (known != condition_types_.end()) {
      if (!is_condition || rt.condition_lineage(s) != known->second) return true;
    } else if (is_condition) {
      if (known_.count(s)) return true;
      if (std::find(stale_conditions_.begin(), stale_conditions_.end(), s->name) ==
          stale_conditions_.end())
        stale_conditions_.push_back(s->name);
    }
  }
  return false;
}

// Whether `text` may use the condition type `name` before defining it: it names it, and the
// first time not as `(define-condition NAME`. Case-insensitively, as the reader folds case.
bool ReusableInterpreter::mentions(std::string_view text, const std::string& name) {
  auto same = [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
           std::tolower(static_cast<unsigned char>(b));
  };
  auto at = std::search(text.begin(), text.end(), name.begin(), name.end(), same);
  if (at == text.end()) return false;
  std::string_view before = text.substr(0, static_cast<size_t>(at - text.begin()));
  while (!before.empty() && std::isspace(static_cast<unsigned char>(before.back())))
    before.remove_suffix(1);
  constexpr std::string_view kDefine = "(define-condition";
  return before.size() < kDefine.size() ||
         !std::equal(kDefine.begin(), kDefine.end(), before.end() - kDefine.size(), same);
}

void ReusableInterpreter::visit(Value v, std::unordered_set<const Object*>& seen,
                                std::vector<Value>& work) {
  if (v.is_object() && seen.insert(v.as_object()).second) work.push_back(v);
}

void ReusableInterpreter::snapshot() {
  Runtime& rt = lisp_->runtime();
  observed_ = layers_.observe ? layers_.observe(*lisp_) : 0;
  gensyms_ = rt.gensym_counter;
  block_tokens_ = rt.next_block_token;
  std::unordered_set<const Object*> seen;
  std::vector<Value> work;
  for (const auto& [name, s] : rt.symbol_table()) {
    symbols_.push_back({s, s->value, s->macro, s->plist, s->flags});
    known_.insert(s);
    if (rt.condition_type_p(Value::object(s))) condition_types_[s] = rt.condition_lineage(s);
    seen.insert(s);
    visit(s->value, seen, work);
    visit(s->macro, seen, work);
    visit(s->plist, seen, work);
  }
  while (!work.empty()) {
    Value v = work.back();
    work.pop_back();
    switch (v.as_object()->type) {
      case Type::Cons: {
        auto* c = v.as<Cons>();
        conses_.push_back({c, c->car, c->cdr});
        visit(c->car, seen, work);
        visit(c->cdr, seen, work);
        break;
      }
      case Type::Vector: {
        auto* vec = v.as<Vector>();
        vectors_.push_back({vec, vec->items, vec->flags});
        for (Value item : vec->items) visit(item, seen, work);
        break;
      }
      case Type::HashTable: {
        auto* h = v.as<HashTable>();
        tables_.push_back({h, h->entries});
        for (const auto& [key, value] : h->entries) {
          visit(key, seen, work);
          visit(value, seen, work);
        }
        break;
      }
      case Type::String:
        strings_.push_back({v.as<String>(), v.as<String>()->data});
        break;
      case Type::Box:
        boxes_.push_back({v.as<Box>(), v.as<Box>()->value});
        visit(v.as<Box>()->value, seen, work);
        break;
      case Type::Closure: {
        auto* f = v.as<Closure>();
        visit(Value::object(f->code), seen, work);
        for (uint32_t i = 0; i < f->nupvals; ++i) visit(f->upvals[i], seen, work);
        break;
      }
      case Type::Code:
        for (Value k : v.as<Code>()->constants) visit(k, seen, work);
        break;
      default:  // symbols are restored above; natives, streams and foreign objects hold no
        break;  // Lisp state an input can reach to change
    }
    pinned_.push_back(v);
  }
  rt.add_root_set(&pinned_);
}

void ReusableInterpreter::restore() {
  Runtime& rt = lisp_->runtime();
  for (const SymbolState& s : symbols_) {
    s.symbol->value = s.value;
    s.symbol->macro = s.macro;
    s.symbol->plist = s.plist;
    s.symbol->flags = s.flags;
  }
  for (const auto& [name, s] : rt.symbol_table()) {
    if (known_.count(s)) continue;
    s->plist = Value::nil();
    if (s->is_keyword()) continue;
    s->value = Value::unbound();
    s->macro = Value::nil();
    s->flags = Symbol::kInterned;
  }
  for (const ConsState& c : conses_) {
    c.cons->car = c.car;
    c.cons->cdr = c.cdr;
  }
  for (const VectorState& v : vectors_) {
    if (v.vector->items != v.items) v.vector->items = v.items;
    v.vector->flags = v.flags;
  }
  for (const TableState& t : tables_) {
    if (t.table->entries == t.entries) continue;
    HashTable* h = t.table;
    h->entries = t.entries;
    h->index.clear();
    h->live = 0;
    for (uint32_t i = 0; i < h->entries.size(); ++i) {
      if (h->entries[i].first.is_unbound()) continue;
      h->index.emplace(h->entries[i].first, i);
      ++h->live;
    }
  }
  for (const StringState& s : strings_)
    if (s.string->data != s.data) s.string->data = s.data;
  for (const BoxState& b : boxes_) b.box->value = b.value;
  rt.gensym_counter = gensyms_;
  rt.next_block_token = block_tokens_;
}

}  // namespace arplan::fuzz
