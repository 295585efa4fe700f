// One sandboxed interpreter that a harness reuses across inputs, reset after each to the state
// it had when set up, so that an input runs as it would in a fresh interpreter and a crash
// replays alone. Making an interpreter (the prelude, prolog.lisp and the plan layer evaluated
// from source) costs far more under ASan than a small input does.
//
// What the reset restores, as snapshotted after setup:
// - every symbol interned then: its global value (functions and special variables included),
//   macro, property list and flags; a symbol interned later loses its value, macro and plist;
// - the contents of every cons, vector, hash table, string and box reachable from those symbols
//   (through closures' captured values and code constants too), so a destructive operation on
//   a prelude list or a global table is undone;
// - the gensym counter and the block-token counter;
// - the plan layer's last trace and recorded code (the scheduler clears the rest at each run).
// What it cannot restore, it detects, and then it makes the interpreter again from scratch: a
// changed Prolog database (fact groups, assert, retract), a changed condition type of the setup,
// and a condition type an earlier input defined, once a later input names it other than by
// first defining it (prepare).
// Not reset: the plan layer's run number (task objects of an earlier input stay invalid), its
// process modules, garbage an input left behind (collected when the heap next fills up).
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "embedding/interpreter.hpp"

namespace arplan::fuzz {

class ReusableInterpreter {
 public:
  // What a harness adds for the layers it installs: `setup` installs them into a fresh
  // interpreter, `observe` reads a counter of the state the reset cannot restore (a change
  // means making the interpreter again), `reset` clears the layers' own state and tells
  // whether it ran Lisp to do so.
  struct Layers {
    std::function<void(Interpreter&)> setup;
    std::function<uint64_t(Interpreter&)> observe;
    std::function<bool(Interpreter&)> reset;
  };

  ReusableInterpreter(Interpreter::Options options, Layers layers)
      : options_(options), layers_(std::move(layers)) {
    rebuild();
  }
  ~ReusableInterpreter();
  ReusableInterpreter(const ReusableInterpreter&) = delete;
  ReusableInterpreter& operator=(const ReusableInterpreter&) = delete;

  Interpreter& lisp() { return *lisp_; }
  size_t rebuilds() const { return rebuilds_; }

  // Puts the interpreter back into its state after setup.
  void reset();
  // The interpreter to run `text` in: made again first when the text may use a condition type
  // an earlier input defined (the one thing reset leaves behind, see above).
  Interpreter& prepare(std::string_view text);

 private:
  struct SymbolState {
    Symbol* symbol;
    Value value, macro, plist;
    uint8_t flags;
  };
  struct ConsState {
    Cons* cons;
    Value car, cdr;
  };
  struct VectorState {
    Vector* vector;
    std::vector<Value> items;
    uint8_t flags;
  };
  struct TableState {
    HashTable* table;
    std::vector<std::pair<Value, Value>> entries;
  };
  struct StringState {
    String* string;
    std::string data;
  };
  struct BoxState {
    Box* box;
    Value value;
  };

  void rebuild();
  void drop();
  // A changed condition type of the setup, or a layer's state, cannot be restored; a new
  // condition type is noted, so that only an input that names it pays for a new interpreter.
  bool changed_beyond_restore();
  // Whether `text` may use the condition type `name` before defining it.
  static bool mentions(std::string_view text, const std::string& name);
  void snapshot();
  void visit(Value v, std::unordered_set<const Object*>& seen, std::vector<Value>& work);
  void restore();

  Interpreter::Options options_;
  Layers layers_;
  std::unique_ptr<Interpreter> lisp_;
  size_t rebuilds_ = 0;
  uint64_t observed_ = 0, gensyms_ = 0, block_tokens_ = 0;
  std::vector<SymbolState> symbols_;
  std::unordered_set<const Symbol*> known_;
  std::unordered_map<const Symbol*, std::vector<Symbol*>> condition_types_;  // and lineages
  std::vector<std::string> stale_conditions_;  // names of condition types inputs defined
  std::vector<ConsState> conses_;
  std::vector<VectorState> vectors_;
  std::vector<TableState> tables_;
  std::vector<StringState> strings_;
  std::vector<BoxState> boxes_;
  std::vector<Value> pinned_;  // every snapshotted object, a GC root so none is reused
};

}  // namespace arplan::fuzz
