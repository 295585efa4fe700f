// The clause store: predicate table, fact groups, assert/retract, and the lazily built argument
// indexes (see database.hpp for the update rules).
#include "reasoning/prolog/database.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>

#include "reasoning/prolog/machine.hpp"

namespace arplan::prolog {

namespace {
constexpr size_t kMaxVarClausesIndexed = 16;  // beyond this, buckets would mostly repeat them
}

std::string Predicate::label() const {
  return std::string(symbol_name(name)) + "/" + std::to_string(arity);
}

ArgIndex* ClauseSet::index_for(int k) {
  if (!index[k]) {
    index[k] = std::make_unique<ArgIndex>();
    for (uint32_t pos = 0; pos < clauses.size() && !index[k]->disabled; ++pos) {
      Cell key = clauses[pos]->keys[k];
      ArgIndex& ix = *index[k];
      if (key == kVarKey) {
        ix.var_clauses.push_back(pos);
        for (auto& [_, b] : ix.buckets) b.push_back(pos);
        if (ix.var_clauses.size() > kMaxVarClausesIndexed) ix.disabled = true;
      } else {
        auto [it, fresh] = ix.buckets.try_emplace(key);
        if (fresh) it->second = ix.var_clauses;
        it->second.push_back(pos);
      }
    }
    if (index[k]->disabled) {
      index[k]->buckets.clear();
      index[k]->var_clauses.clear();
    }
  }
  return index[k]->disabled ? nullptr : index[k].get();
}

void ClauseSet::add_to_indexes(uint32_t pos) {
  for (int k = 0; k < kKeyArgs; ++k) {
    ArgIndex* ix = index[k].get();
    if (!ix || ix->disabled) continue;
    Cell key = clauses[pos]->keys[k];
    if (key == kVarKey) {
      // Buckets are read by running calls through their own positions, so growing them is
      // safe; dropping them is not, which is why a disabled index keeps its (empty) object.
      ix->var_clauses.push_back(pos);
      for (auto& [_, b] : ix->buckets) b.push_back(pos);
      if (ix->var_clauses.size() > kMaxVarClausesIndexed) ix->disabled = true;
    } else {
      auto [it, fresh] = ix->buckets.try_emplace(key);
      if (fresh) it->second = ix->var_clauses;
      it->second.push_back(pos);
    }
  }
}

Database::Database(Runtime& rt) : rt(rt) {
  auto s = [&](const char* name) { return Value::object(rt.intern(name)); };
  sym = {s("and"),    s("or"),   s("not"), s("thnot"), s("->"),   s("*->"),   s("once"),
         s("ignore"), s("call"), s("cut"), s("true"),  s("fail"), s("false"), s("findall"),
         s("forall"), s("<-"),   s("+"),   s("-"),     s("*")};
}

Database::~Database() {
  for (ClauseSet* s : retired_) release(s);
  for (auto& [_, p] : preds_)
    if (p->set) release(p->set);
}

Predicate* Database::find(Value name, int arity) const {
  auto it = preds_.find({name.bits(), arity});
  return it == preds_.end() ? nullptr : it->second.get();
}

Predicate* Database::predicate(Value name, int arity) {
  auto& slot = preds_[{name.bits(), arity}];
  if (!slot) {
    slot = std::make_unique<Predicate>();
    slot->name = name;
    slot->arity = arity;
  }
  return slot.get();
}

void Database::define_builtin(std::string_view name, int arity, BuiltinFn fn) {
  Predicate* p = predicate(Value::object(rt.intern(name)), arity);
  p->kind = Predicate::Kind::Builtin;
  p->builtin = fn;
}

void Database::define_native(std::string_view name, int arity, NativePredicate fn) {
  Predicate* p = predicate(Value::object(rt.intern(name)), arity);
  if (p->kind == Predicate::Kind::Builtin || !p->groups.empty() || p->dynamic)
    throw std::invalid_argument("define_native_predicate: " + p->label() +
                                " already has clauses or is a builtin");
  p->kind = Predicate::Kind::Native;
  p->native = std::move(fn);
}

void Database::release(ClauseSet* s) {
  for (Clause* c : s->clauses)
    if (--c->refs == 0) delete c;
  delete s;
}

void Database::replace_set(Predicate* p, std::vector<Clause*> clauses) {
  auto* s = new ClauseSet;
  s->clauses = std::move(clauses);
  for (Clause* c : s->clauses) {
    c->refs++;
    s->note_keys(c);
  }
  ClauseSet* old = p->set;
  p->set = s;
  if (!old) return;
  if (machines_.empty())
    release(old);
  else
    retired_.push_back(old);
}

void Database::define_group(Ctx& cx, Value name, std::vector<Value> extendable,
                            std::vector<Clause*> clauses, bool library) {
  auto owned = [&] {
    for (Clause* c : clauses) delete c;
  };
  FactGroup* g = nullptr;
  for (auto& existing : groups_)
    if (existing->name == name) g = existing.get();
  for (Clause* c : clauses) {
    Predicate* p = c->pred;
    std::string problem;
    if (p->kind != Predicate::Kind::Clauses) {
      problem = "Prolog: fact group " + std::string(symbol_name(name)) +
                " cannot define clauses for " + p->label() + ", which is built in";
    } else if (p->dynamic) {
      problem = "Prolog: fact group " + std::string(symbol_name(name)) + " cannot define " +
                p->label() + ": it is a dynamic predicate (made by assert)";
    } else {
      for (FactGroup* other : p->groups) {
        if (other == g) continue;
        if (std::find(extendable.begin(), extendable.end(), p->name) == extendable.end())
          problem = "Prolog: predicate " + p->label() + " is already defined in fact group " +
                    std::string(symbol_name(other->name)) + "; fact group " +
                    std::string(symbol_name(name)) + " must list " +
                    std::string(symbol_name(p->name)) +
                    " among its extendable predicates to add clauses to it";
      }
    }
    if (!problem.empty()) {
      owned();
      signal_error(cx, cx.rt.sym.error, problem);
    }
  }
  if (!g) {
    groups_.push_back(std::make_unique<FactGroup>());
    g = groups_.back().get();
    g->name = name;
  }
  std::vector<Predicate*> affected;
  auto note = [&](Predicate* p) {
    if (std::find(affected.begin(), affected.end(), p) == affected.end()) affected.push_back(p);
  };
  for (Clause* c : g->clauses) note(c->pred);
  ++generation;
  for (Clause* c : clauses) {
    note(c->pred);
    c->group = g;
    c->born = generation;
  }
  g->clauses = std::move(clauses);
  g->extendable = std::move(extendable);
  g->library = library;
  for (Predicate* p : affected) {
    bool defines =
        std::any_of(g->clauses.begin(), g->clauses.end(), [&](Clause* c) { return c->pred == p; });
    auto at = std::find(p->groups.begin(), p->groups.end(), g);
    if (defines && at == p->groups.end()) p->groups.push_back(g);
    if (!defines && at != p->groups.end()) p->groups.erase(at);
    std::vector<Clause*> list;
    for (FactGroup* grp : p->groups)
      for (Clause* c : grp->clauses)
        if (c->pred == p) list.push_back(c);
    replace_set(p, std::move(list));
  }
}

void Database::check_dynamic(Ctx& cx, Predicate* p, const char* what) {
  if (p->kind != Predicate::Kind::Clauses)
    signal_error(cx, cx.rt.sym.error,
                 std::string("Prolog: cannot ") + what + " " + p->label() + ": it is built in");
  if (!p->groups.empty())
    signal_error(cx, cx.rt.sym.error,
                 std::string("Prolog: cannot ") + what + " " + p->label() +
                     ": it is defined by fact group " +
                     std::string(symbol_name(p->groups.front()->name)) +
                     "; only dynamic predicates can be asserted into or retracted from");
}

void Database::assert_clause(Ctx& cx, Clause* c, bool at_end) {
  Predicate* p = c->pred;
  try {
    check_dynamic(cx, p, "assert into");
  } catch (...) {
    delete c;
    throw;
  }
  p->dynamic = true;
  c->born = ++generation;
  if (!p->set) replace_set(p, {});
  if (at_end) {
    p->set->clauses.push_back(c);
    p->set->note_keys(c);
    c->refs++;
    p->set->add_to_indexes(static_cast<uint32_t>(p->set->clauses.size() - 1));
    return;
  }
  std::vector<Clause*> list{c};
  for (Clause* old : p->set->clauses)
    if (old->erased == std::numeric_limits<uint64_t>::max()) list.push_back(old);
  replace_set(p, std::move(list));
}

void Database::erase(Clause* c) {
  c->erased = ++generation;
  Predicate* p = c->pred;
  if (std::find(dirty_.begin(), dirty_.end(), p) == dirty_.end()) dirty_.push_back(p);
  if (machines_.empty()) reclaim();
}

void Database::detach(Machine* m) {
  machines_.erase(std::find(machines_.begin(), machines_.end(), m));
  if (machines_.empty()) reclaim();
}

void Database::reclaim() {
  for (ClauseSet* s : retired_) release(s);
  retired_.clear();
  std::vector<Predicate*> dirty;
  dirty.swap(dirty_);
  for (Predicate* p : dirty) {
    std::vector<Clause*> live;
    for (Clause* c : p->set->clauses)
      if (c->erased == std::numeric_limits<uint64_t>::max()) live.push_back(c);
    replace_set(p, std::move(live));
  }
}

void Database::trace(Marker& m) const {
  auto trace_set = [&](const ClauseSet* s) {
    for (const Clause* c : s->clauses) c->trace(m);
  };
  for (auto& [_, p] : preds_) {
    m.mark(p->name);
    if (p->set) trace_set(p->set);
  }
  for (const ClauseSet* s : retired_) trace_set(s);
  for (auto& g : groups_) {
    m.mark(g->name);
    for (Value v : g->extendable) m.mark(v);
    for (const Clause* c : g->clauses) c->trace(m);
  }
  for (const Machine* mc : machines_) mc->trace(m);
}

}  // namespace arplan::prolog
