// The compiled form of clauses and queries. A clause is compiled once, when it is defined:
// its head arguments become cell templates the solver unifies against directly, and its body
// becomes a flat instruction list in which the control constructs (and, or, ->, thnot,
// findall, ...) are already jumps and choicepoint operations. Nothing walks conses per call.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "reasoning/prolog/terms.hpp"

namespace arplan::prolog {

struct Predicate;
class Database;
struct FactGroup;

// Template cells: atoms as in the store; a variable is kRefTag with its number in the clause
// frame (bit 3 set on its first occurrence in the head, where it binds without unifying); a
// cons is kConsTag with the distance from the template cell to its two cells.
inline Cell template_var(uint32_t n, bool first) { return (Cell{n} << 4) | (first ? 8 : 0) | 4; }
inline uint32_t template_var_number(Cell c) { return static_cast<uint32_t>(c >> 4); }
inline bool template_var_first(Cell c) { return c & 8; }

enum class Op : uint8_t {
  Call,     // call pred with args
  Meta,     // call the goal term in args[0], plus `nargs - 1` extra arguments
  Cut,      // cut to the clause's barrier
  Mark,     // frame slot a := the current choicepoint height
  CutTo,    // cut to the height in slot a
  SoftCut,  // disable the choicepoint whose height is in slot a (for *->)
  Try,      // push a choicepoint that resumes at this + a
  Jump,     // continue at this + a
  Fail,
  Proceed,       // end of a clause body
  Halt,          // end of a query: a solution
  FindallBegin,  // slot a := a new collector
  FindallAdd,    // copy args[0] into the collector in slot a
  FindallEnd,    // unify args[0] with the collected list; drop the collector
};

struct Instr {
  Op op;
  uint8_t nargs = 0;
  int32_t a = 0;
  const Cell* args = nullptr;  // nargs argument templates
  Predicate* pred = nullptr;
};

constexpr int kKeyArgs = 3;  // arguments whose keys every clause keeps for quick rejection

struct Clause {
  std::vector<Cell> cells;  // head argument templates first, then goal templates and conses
  std::vector<Instr> code;  // empty for a fact
  uint32_t arity = 0;
  uint32_t nvars = 0;  // frame size: variables and control slots
  Cell keys[kKeyArgs] = {kVarKey, kVarKey, kVarKey};
  // Logical update view: a call sees the clauses alive at the generation it started in.
  uint64_t born = 0;
  uint64_t erased = std::numeric_limits<uint64_t>::max();
  // The body is one call and nothing after it: the solver runs it without a frame.
  bool single_call = false;
  uint32_t refs = 0;           // clause sets holding it
  FactGroup* group = nullptr;  // null for asserted clauses
  Predicate* pred = nullptr;
  bool alive_at(uint64_t gen) const { return born <= gen && gen < erased; }
  void trace(Marker& m) const;
};

// The variables of a compiled query or meta-call goal, by frame number, with their symbols.
using VarNames = std::vector<std::pair<Value, uint32_t>>;

// Compiles `(HEAD . BODY)`: HEAD is (name args...) or a bare name; BODY a list of goals.
Clause* compile_clause(Ctx& cx, Database& db, Value head, Value body);
// Compiles a goal as a headless clause ending in Halt (a query) or Proceed (a meta-call).
// Variables listed in `preset` come first, in order; `names` receives every named variable.
Clause* compile_goal(Ctx& cx, Database& db, Value goal, bool is_query, const VarNames& preset,
                     VarNames* names);

// A Prolog goal as text, for error messages: (< foo 3).
std::string goal_text(Ctx& cx, Value goal);

}  // namespace arplan::prolog
