// The clause store: predicates keyed by name and arity, the fact groups that define them, the
// dynamic (asserted) ones, and the argument indexes the solver picks candidates from.
//
// Clause sets follow the logical update view: a running call keeps seeing the clauses that
// were alive when it started. Assert appends in place and retract only stamps an erasure
// generation, so neither copies anything; redefining a fact group builds a fresh set, and the
// old one is kept (retired) until no solver is alive.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "reasoning/prolog/clause.hpp"
#include "reasoning/prolog/native_predicates.hpp"

namespace arplan::prolog {

class Machine;
using BuiltinFn = bool (*)(Machine& m, const Cell* args, int nargs);

// Candidate clauses for one bound argument value: positions in ClauseSet::clauses, in order.
using Bucket = std::vector<uint32_t>;

struct ArgIndex {
  std::unordered_map<Cell, Bucket> buckets;
  Bucket var_clauses;     // clauses with a variable here; they are in every bucket too
  bool disabled = false;  // too many variable clauses for an index to pay
};

struct ClauseSet {
  std::vector<Clause*> clauses;
  std::unique_ptr<ArgIndex> index[kKeyArgs + 1];  // built on first use, per argument
  uint8_t key_mask = 0;  // bit k: some clause has a non-variable argument k
  void note_keys(const Clause* c) {
    for (int k = 0; k < kKeyArgs; ++k)
      if (c->keys[k] != kVarKey) key_mask |= uint8_t(1u << k);
  }
  // The index of argument k, built if needed; null when the argument is not worth indexing.
  ArgIndex* index_for(int k);
  void add_to_indexes(uint32_t position);
};

struct Predicate {
  enum class Kind : uint8_t { Clauses, Builtin, Native };
  Value name;
  int arity;
  Kind kind = Kind::Clauses;
  bool dynamic = false;  // asserted into: absent clauses mean failure, not an error
  ClauseSet* set = nullptr;
  std::vector<FactGroup*> groups;  // the groups defining it, in order of first definition
  BuiltinFn builtin = nullptr;
  NativePredicate native;
  bool defined() const { return kind != Kind::Clauses || dynamic || !groups.empty(); }
  std::string label() const;  // name/arity
};

struct FactGroup {
  Value name;
  std::vector<Value> extendable;  // predicate names this group may share with other groups
  std::vector<Clause*> clauses;   // in definition order
  bool library = false;           // the engine's own member, append, ...
};

class Database {
 public:
  explicit Database(Runtime& rt);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  Runtime& rt;
  Predicate* predicate(Value name, int arity);  // made (undefined) on first mention
  Predicate* find(Value name, int arity) const;

  void define_builtin(std::string_view name, int arity, BuiltinFn fn);
  void define_native(std::string_view name, int arity, NativePredicate fn);

  // (Re)defines a fact group from its compiled clauses; errors leave the database unchanged.
  void define_group(Ctx& cx, Value name, std::vector<Value> extendable,
                    std::vector<Clause*> clauses, bool library);

  // Dynamic predicates.
  void assert_clause(Ctx& cx, Clause* c, bool at_end);
  void erase(Clause* c);
  // Errors unless p may be asserted into or retracted from.
  void check_dynamic(Ctx& cx, Predicate* p, const char* what);

  uint64_t generation = 1;

  // Live solvers: their heaps are GC roots, and retired clause sets wait for them.
  void attach(Machine* m) { machines_.push_back(m); }
  void detach(Machine* m);

  // Symbols the compiler (control constructs) and the arithmetic fast path recognise.
  struct Symbols {
    Value and_, or_, not_, thnot, if_then, soft_if, once, ignore, call, cut, true_, fail, false_,
        findall, forall, rule, plus, minus, times;
  } sym;

  void trace(Marker& m) const;

 private:
  void replace_set(Predicate* p, std::vector<Clause*> clauses);
  void release(ClauseSet* s);
  void reclaim();
  struct KeyHash {
    size_t operator()(const std::pair<uint64_t, int>& k) const {
      return std::hash<uint64_t>{}(k.first * 31 + static_cast<uint64_t>(k.second));
    }
  };
  std::unordered_map<std::pair<uint64_t, int>, std::unique_ptr<Predicate>, KeyHash> preds_;
  std::vector<std::unique_ptr<FactGroup>> groups_;
  std::vector<ClauseSet*> retired_;
  std::vector<Predicate*> dirty_;  // predicates with erased clauses to compact
  std::vector<Machine*> machines_;
};

// The database of a runtime (made by install_prolog); machines share its ownership, so it
// outlives every query whatever order the heap finalises objects in.
std::shared_ptr<Database> database_of(Runtime& rt);

}  // namespace arplan::prolog
