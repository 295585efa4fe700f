// The term store: allocation, unification, comparison and conversion to and from Lisp values.
// Every walk over a term loops along cdrs and recurses only into cars, under the C stack check,
// so long lists cost no C stack at all.
#include "reasoning/prolog/terms.hpp"

#include <cstdlib>
#include <functional>
#include <new>
#include <string_view>

namespace arplan::prolog {

namespace {

bool is_string(Cell c) { return atom_value(c).is(Type::String); }
double float_of(Cell c) { return atom_value(c).as<Float>()->value; }

}  // namespace

bool atoms_equal(Cell a, Cell b) {
  if (a == b) return true;
  Value x = atom_value(a), y = atom_value(b);
  if (!x.is_object() || !y.is_object() || x.as_object()->type != y.as_object()->type) return false;
  if (x.is(Type::String)) return x.as<String>()->data == y.as<String>()->data;
  if (x.is(Type::Float)) return x.as<Float>()->value == y.as<Float>()->value;
  return false;
}

Cell hashed_atom_key(Cell atom) {
  size_t h;
  if (is_string(atom)) {
    h = std::hash<std::string_view>{}(atom_value(atom).as<String>()->data);
  } else {
    double d = float_of(atom);
    if (d == 0) d = 0;  // -0.0 and 0.0 are one value
    uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    h = std::hash<uint64_t>{}(bits);
  }
  return (Cell{h} << 5) | 0x16;  // low bits 10110: never an atom, kVarKey or kConsKey
}

bool is_variable_symbol(Value v) {
  if (!v.is(Type::Symbol)) return false;
  auto* s = v.as<Symbol>();
  return !s->is_keyword() && s->name.size() > 1 && s->name[0] == '?';
}

bool is_anonymous_symbol(Value v) {
  return v.is(Type::Symbol) && !v.as<Symbol>()->is_keyword() && v.as<Symbol>()->name == "?_";
}

TermStore::TermStore() { grow(1024); }
TermStore::~TermStore() { std::free(cells_); }

void TermStore::grow(uint32_t n) {
  uint64_t want = uint64_t{cap_} * 2;
  if (want < uint64_t{top_} + n) want = uint64_t{top_} + n;
  if (want > cell_limit) {
    if (uint64_t{top_} + n > cell_limit) exhausted(uint64_t{top_} + n);
    want = cell_limit;
  }
  auto* p = static_cast<Cell*>(std::realloc(cells_, want * sizeof(Cell)));
  if (!p) throw std::bad_alloc();
  cells_ = p;
  cap_ = static_cast<uint32_t>(want);
}

void TermStore::exhausted(uint64_t cells) const {
  if (cx)
    signal_error(*cx, cx->rt.sym.heap_exhausted,
                 "Prolog term store exhausted: " + std::to_string(cells) + " cells, more than " +
                     std::to_string(cell_limit) + " (a runaway recursion?)");
  throw std::bad_alloc();
}

bool TermStore::unify(Cell a, Cell b) {
  size_t base = pending_.size();
  for (;;) {
    a = deref(a);
    b = deref(b);
    if (a != b) {
      bool ok;
      if (is_ref(a)) {
        // Younger variables point at older ones, so bindings rarely need the trail.
        if (is_ref(b) && cell_index(b) > cell_index(a))
          ok = bind(cell_index(b), a);
        else
          ok = bind(cell_index(a), b);
      } else if (is_ref(b)) {
        ok = bind(cell_index(b), a);
      } else if (is_cons(a) && is_cons(b)) {
        pending_.emplace_back(cells_[cell_index(a) + 1], cells_[cell_index(b) + 1]);
        a = cells_[cell_index(a)];
        b = cells_[cell_index(b)];
        continue;
      } else {
        ok = !is_cons(a) && !is_cons(b) && atoms_equal(a, b);
      }
      if (!ok) {
        pending_.resize(base);
        return false;
      }
    }
    if (pending_.size() == base) return true;
    a = pending_.back().first;
    b = pending_.back().second;
    pending_.pop_back();
  }
}

bool TermStore::occurs(uint32_t var, Cell t) const {
  std::vector<Cell> todo{t};
  while (!todo.empty()) {
    Cell c = deref(todo.back());
    todo.pop_back();
    if (is_ref(c)) {
      if (cell_index(c) == var) return true;
    } else if (is_cons(c)) {
      todo.push_back(cells_[cell_index(c)]);
      todo.push_back(cells_[cell_index(c) + 1]);
    }
  }
  return false;
}

bool TermStore::ground(Cell t) const {
  std::vector<Cell> todo{t};
  while (!todo.empty()) {
    Cell c = deref(todo.back());
    todo.pop_back();
    if (is_ref(c)) return false;
    if (is_cons(c)) {
      todo.push_back(cells_[cell_index(c)]);
      todo.push_back(cells_[cell_index(c) + 1]);
    }
  }
  return true;
}

bool TermStore::identical(Cell a, Cell b) const { return compare(a, b) == 0; }

namespace {

int order_class(Cell c) {
  if (is_ref(c)) return 0;
  if (is_cons(c)) return 5;
  Value v = atom_value(c);
  if (v.is_number()) return 1;
  if (v.is_symbol()) return 2;
  if (v.is(Type::String)) return 3;
  return 4;
}

int compare_atoms(Cell a, Cell b, int cls) {
  Value x = atom_value(a), y = atom_value(b);
  switch (cls) {
    case 1: {
      if (x.is_fixnum() && y.is_fixnum())
        return x.as_fixnum() < y.as_fixnum() ? -1 : x.as_fixnum() > y.as_fixnum();
      double dx = x.is_fixnum() ? double(x.as_fixnum()) : x.as<Float>()->value;
      double dy = y.is_fixnum() ? double(y.as_fixnum()) : y.as<Float>()->value;
      if (dx != dy) return dx < dy ? -1 : 1;
      return int(x.is_fixnum()) - int(y.is_fixnum());  // 1.0 before 1, as in ISO
    }
    case 2: {
      int r = symbol_name(x).compare(symbol_name(y));
      return r ? r : (a < b ? -1 : a > b);
    }
    case 3:
      return x.as<String>()->data.compare(y.as<String>()->data);
    default:
      return a < b ? -1 : a > b;
  }
}

}  // namespace

int TermStore::compare(Cell a, Cell b) const {
  std::vector<std::pair<Cell, Cell>> todo{{a, b}};
  while (!todo.empty()) {
    Cell x = deref(todo.back().first), y = deref(todo.back().second);
    todo.pop_back();
    if (x == y) continue;
    int cx_ = order_class(x), cy = order_class(y);
    if (cx_ != cy) return cx_ < cy ? -1 : 1;
    if (cx_ == 0) return cell_index(x) < cell_index(y) ? -1 : 1;
    if (cx_ == 5) {
      todo.emplace_back(cells_[cell_index(x) + 1], cells_[cell_index(y) + 1]);
      todo.emplace_back(cells_[cell_index(x)], cells_[cell_index(y)]);
      continue;
    }
    if (int r = compare_atoms(x, y, cx_)) return r;
  }
  return 0;
}

Cell TermStore::from_lisp(Ctx& cx, Value v) {
  if (!v.is_cons()) return atom_cell(v);
  cx.check_c_stack();
  uint32_t first = alloc(2);
  uint32_t at = first;
  for (;;) {
    Cell car = from_lisp(cx, v.as<Cons>()->car);  // may grow the store: index, don't point
    cells_[at] = car;
    v = v.as<Cons>()->cdr;
    if (!v.is_cons()) {
      cells_[at + 1] = atom_cell(v);
      return make_cons(first);
    }
    uint32_t next = alloc(2);
    cells_[at + 1] = make_cons(next);
    at = next;
  }
}

Value TermStore::to_lisp(Ctx& cx, Cell c, std::unordered_map<uint32_t, Value>& names) {
  // A finite term has fewer conses than the store has cells; more means a cycle, which only
  // unification without the occurs check can build.
  size_t budget = top_;
  return to_lisp(cx, c, names, budget);
}

Value TermStore::to_lisp(Ctx& cx, Cell c, std::unordered_map<uint32_t, Value>& names,
                         size_t& budget) {
  auto leaf = [&](Cell x) -> Value {
    if (!is_ref(x)) return atom_value(x);
    auto [it, fresh] = names.try_emplace(cell_index(x));
    if (fresh) it->second = cx.rt.make_symbol("?_G" + std::to_string(cell_index(x)));
    return it->second;
  };
  auto spend = [&] {
    if (budget-- == 0)
      signal_error(cx, cx.rt.sym.error,
                   "Prolog: cannot turn a cyclic term into a Lisp value (it was made by "
                   "unification without the occurs check; see :occurs-check)");
  };
  c = deref(c);
  if (!is_cons(c)) return leaf(c);
  cx.check_c_stack();
  spend();
  Value head = cx.rt.cons(Value::nil(), Value::nil());
  Value tail = head;
  for (;;) {
    Value car = to_lisp(cx, cells_[cell_index(c)], names, budget);
    tail.as<Cons>()->car = car;
    c = deref(cells_[cell_index(c) + 1]);
    if (!is_cons(c)) {
      tail.as<Cons>()->cdr = leaf(c);
      return head;
    }
    spend();
    Value next = cx.rt.cons(Value::nil(), Value::nil());
    tail.as<Cons>()->cdr = next;
    tail = next;
  }
}

void TermStore::trace(Marker& m) const {
  for (uint32_t i = 0; i < top_; ++i)
    if (is_atomic(cells_[i])) m.mark(atom_value(cells_[i]));
}

void TermCopies::add(const TermStore& from, Cell t) {
  vars_.clear();
  roots.push_back(copy(from, t));
  // Copies outlive backtracking, so a findall over endless solutions grows them, not the
  // store: they answer to the store's limit.
  if (cells.size() > from.cell_limit) from.exhausted(cells.size());
}

Cell TermCopies::copy(const TermStore& from, Cell t) {
  auto leaf = [&](Cell x) -> Cell {
    if (!is_ref(x)) return x;
    for (auto& [store_index, copy_index] : vars_)
      if (store_index == cell_index(x)) return make_ref(copy_index);
    auto j = static_cast<uint32_t>(cells.size());
    cells.push_back(make_ref(j));
    vars_.emplace_back(cell_index(x), j);
    return make_ref(j);
  };
  t = from.deref(t);
  if (!is_cons(t)) return leaf(t);
  auto first = static_cast<uint32_t>(cells.size());
  cells.resize(first + 2);
  uint32_t at = first;
  const Cell* src = from.cells();
  for (;;) {
    Cell car = copy(from, src[cell_index(t)]);
    cells[at] = car;
    t = from.deref(src[cell_index(t) + 1]);
    if (!is_cons(t)) {
      Cell cdr = leaf(t);
      cells[at + 1] = cdr;
      return make_cons(first);
    }
    auto next = static_cast<uint32_t>(cells.size());
    cells.resize(next + 2);
    cells[at + 1] = make_cons(next);
    at = next;
  }
}

void TermCopies::trace(Marker& m) const {
  for (Cell c : cells)
    if (is_atomic(c)) m.mark(atom_value(c));
  for (Cell c : roots)
    if (is_atomic(c)) m.mark(atom_value(c));
}

}  // namespace arplan::prolog
