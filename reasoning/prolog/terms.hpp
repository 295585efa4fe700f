// Prolog terms inside the solver: one 64-bit cell per word, in a term store the solver owns.
// Atoms are the runtime's own Values stored verbatim; variables and conses get the two tags a
// Lisp Value never uses, so converting between Lisp terms and cells is a tag test per word and
// nothing in the hot path touches the Lisp heap.
#pragma once

#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "runtime/runtime.hpp"

namespace arplan::prolog {

// Low three bits of a cell: 000 object or nil, xx1 fixnum, 010 character (all as in Value),
// 100 variable reference, 110 cons (car and cdr in two consecutive cells).
using Cell = uint64_t;
constexpr Cell kRefTag = 4;
constexpr Cell kConsTag = 6;

inline bool is_ref(Cell c) { return (c & 7) == kRefTag; }
inline bool is_cons(Cell c) { return (c & 7) == kConsTag; }
inline bool is_atomic(Cell c) { return (c & 5) != 4; }
inline uint32_t cell_index(Cell c) { return static_cast<uint32_t>(c >> 3); }
inline Cell make_ref(uint32_t i) { return (Cell{i} << 3) | kRefTag; }
inline Cell make_cons(uint32_t i) { return (Cell{i} << 3) | kConsTag; }
inline Cell atom_cell(Value v) { return v.bits(); }
inline Value atom_value(Cell c) { return Value::from_bits(c); }

// Atoms unify when eq, or when both are strings with the same bytes or floats of one value.
bool atoms_equal(Cell a, Cell b);

// Index keys: an atom's own bits, or a content hash for strings and floats (so equal strings
// share a key). kVarKey matches everything; kConsKey stands for any cons.
constexpr Cell kVarKey = 6;
constexpr Cell kConsKey = 14;
Cell hashed_atom_key(Cell atom);
inline Cell atom_key(Cell atom) {
  Value v = atom_value(atom);
  if (!v.is_object()) return atom;
  Type t = v.as_object()->type;
  return t == Type::String || t == Type::Float ? hashed_atom_key(atom) : atom;
}

// A Prolog variable is a symbol whose name starts with '?' and is longer than that; `?_`
// alone is anonymous (every occurrence distinct).
bool is_variable_symbol(Value v);
bool is_anonymous_symbol(Value v);

// The heap of one solver: cells, the trail of bindings to undo on backtracking, and the
// unifier. Indices, not pointers, so the cell array may grow.
class TermStore {
 public:
  TermStore();
  ~TermStore();
  TermStore(const TermStore&) = delete;
  TermStore& operator=(const TermStore&) = delete;

  uint32_t top() const { return top_; }
  Cell* cells() { return cells_; }
  const Cell* cells() const { return cells_; }
  Cell& at(uint32_t i) { return cells_[i]; }
  uint32_t alloc(uint32_t n) {
    if (cap_ - top_ < n) grow(n);
    uint32_t at = top_;
    top_ += n;
    return at;
  }
  uint32_t new_var() {
    uint32_t i = alloc(1);
    cells_[i] = make_ref(i);
    return i;
  }
  void reset_top(uint32_t t) { top_ = t; }
  // Cells at or above the heap boundary were made after the newest choicepoint: binding them
  // needs no trail entry, because backtracking discards them anyway.
  uint32_t boundary = 0;
  bool occurs_check = false;
  uint32_t cell_limit = 1u << 28;  // 2 GiB of cells; more is a runaway computation
  Ctx* cx = nullptr;               // for the error when the limit is hit
  // Signals heap-exhausted: more than cell_limit cells, here or in copies made from here.
  [[noreturn]] void exhausted(uint64_t cells) const;

  Cell deref(Cell c) const {
    while (is_ref(c)) {
      Cell n = cells_[cell_index(c)];
      if (n == c) break;
      c = n;
    }
    return c;
  }
  bool is_unbound(Cell c) const { return is_ref(c) && cells_[cell_index(c)] == c; }

  // Binds variable i (unbound) to v. Fails only under the occurs check.
  bool bind(uint32_t i, Cell v) {
    if (occurs_check && is_cons(v) && occurs(i, v)) return false;
    cells_[i] = v;
    if (i < boundary) trail_.push_back(i);
    return true;
  }
  bool unify(Cell a, Cell b);
  bool occurs(uint32_t var, Cell t) const;
  bool ground(Cell t) const;
  // Structural identity (==): variables equal only to themselves.
  bool identical(Cell a, Cell b) const;
  // The standard order of terms: variables < numbers < symbols < strings < other atoms <
  // conses. Returns <0, 0, >0.
  int compare(Cell a, Cell b) const;

  size_t trail_size() const { return trail_.size(); }
  void undo_to(size_t mark) {
    while (trail_.size() > mark) {
      uint32_t i = trail_.back();
      trail_.pop_back();
      cells_[i] = make_ref(i);
    }
  }

  // Lisp values to cells: conses become cells; everything else is an atom, ?symbols too.
  Cell from_lisp(Ctx& cx, Value v);
  // Cells to Lisp values. Unbound variables print as the symbol `names` gives them, or as a
  // fresh uninterned ?_G<n>, remembered in `names` so one variable keeps one name.
  Value to_lisp(Ctx& cx, Cell c, std::unordered_map<uint32_t, Value>& names);
  Value to_lisp(Ctx& cx, Cell c) {
    std::unordered_map<uint32_t, Value> names;
    return to_lisp(cx, c, names);
  }

  // The GC sees every atom a live cell holds.
  void trace(Marker& m) const;

 private:
  void grow(uint32_t n);
  Value to_lisp(Ctx& cx, Cell c, std::unordered_map<uint32_t, Value>& names, size_t& budget);
  Cell* cells_ = nullptr;
  uint32_t top_ = 0, cap_ = 0;
  std::vector<uint32_t> trail_;
  std::vector<std::pair<Cell, Cell>> pending_;  // the unifier's explicit stack
};

// Terms copied out of a store (findall results), each with its own variables. Cons and
// variable indices are relative to `cells`, so the copies survive backtracking in the store.
struct TermCopies {
  std::vector<Cell> cells;
  std::vector<Cell> roots;
  void add(const TermStore& from, Cell t);
  // A cell of the copy moved to `base` in a store.
  static Cell relocate(Cell c, uint32_t base) { return is_atomic(c) ? c : c + (Cell{base} << 3); }
  void trace(Marker& m) const;

 private:
  Cell copy(const TermStore& from, Cell t);
  std::vector<std::pair<uint32_t, uint32_t>> vars_;  // store index -> copy index, per term
};

}  // namespace arplan::prolog
