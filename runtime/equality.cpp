// eql, equal and equalp, and the hashing that hash tables of each test use (the evaluator and
// the hash tables need them, so they are core). Structural comparison walks an explicit work list
// rather than the C stack, so a 1e6-deep nested list compares fine; hashing looks only at a bounded
// prefix of a structure for the same reason.
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

#include "runtime/runtime.hpp"

namespace arplan {

namespace {

inline bool is_float(Value v) { return v.is(Type::Float); }
inline double float_of(Value v) { return v.as<Float>()->value; }
inline unsigned char fold_case(unsigned char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<unsigned char>(c - 'A' + 'a') : c;
}
inline uint32_t fold_char(uint32_t c) {
  return c < 128 ? fold_case(static_cast<unsigned char>(c)) : c;
}

// The pairs still to compare. The inline buffer keeps shallow comparisons free of heap
// allocation; deep structures spill into the vector.
class PairStack {
 public:
  void push(Value a, Value b) {
    if (n_ < kInline) {
      inline_[n_] = {a, b};
    } else {
      spill_.push_back({a, b});
    }
    ++n_;
  }
  bool pop(Value& a, Value& b) {
    if (n_ == 0) return false;
    --n_;
    const Pair& p = n_ < kInline ? inline_[n_] : spill_[n_ - kInline];
    a = p.a;
    b = p.b;
    if (n_ >= kInline) spill_.pop_back();
    return true;
  }

 private:
  struct Pair {
    Value a, b;
  };
  static constexpr size_t kInline = 32;
  Pair inline_[kInline];
  std::vector<Pair> spill_;
  size_t n_ = 0;
};

// = on two numbers, exact even when a fixnum is too large for a double to hold exactly.
bool numbers_equal(Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) return a == b;
  if (is_float(a) && is_float(b)) return float_of(a) == float_of(b);
  int64_t i = a.is_fixnum() ? a.as_fixnum() : b.as_fixnum();
  double d = a.is_fixnum() ? float_of(b) : float_of(a);
  if (!(d >= -0x1p62 && d < 0x1p62) || d != std::floor(d)) return false;
  return static_cast<int64_t>(d) == i;
}

Value seq_elt(Value v, size_t i) {
  if (v.is(Type::String)) {
    return Value::character(static_cast<unsigned char>(v.as<String>()->data[i]));
  }
  return v.as<Vector>()->items[i];
}
size_t seq_len(Value v) {
  return v.is(Type::String) ? v.as<String>()->data.size() : v.as<Vector>()->items.size();
}
bool is_array(Value v) { return v.is(Type::String) || v.is(Type::Vector); }

// Compares two non-cons values (or a cons with a non-cons). Containers equalp compares
// element by element push their element pairs onto `todo`.
template <bool Equalp>
bool atoms_match(Value a, Value b, PairStack& todo) {
  if (a == b) return true;
  if (a.is_number() && b.is_number()) {
    if constexpr (Equalp) return numbers_equal(a, b);
    return is_float(a) && is_float(b) &&
           std::bit_cast<uint64_t>(float_of(a)) == std::bit_cast<uint64_t>(float_of(b));
  }
  if (a.is(Type::String) && b.is(Type::String)) {
    const std::string& x = a.as<String>()->data;
    const std::string& y = b.as<String>()->data;
    if (x.size() != y.size()) return false;
    if constexpr (!Equalp) return x == y;
    for (size_t i = 0; i < x.size(); ++i) {
      if (fold_case(x[i]) != fold_case(y[i])) return false;
    }
    return true;
  }
  if constexpr (Equalp) {
    if (a.is_char() && b.is_char()) return fold_char(a.as_char()) == fold_char(b.as_char());
    if (is_array(a) && is_array(b)) {
      size_t n = seq_len(a);
      if (n != seq_len(b)) return false;
      for (size_t i = 0; i < n; ++i) todo.push(seq_elt(a, i), seq_elt(b, i));
      return true;
    }
    if (a.is(Type::HashTable) && b.is(Type::HashTable)) {
      HashTable* x = a.as<HashTable>();
      HashTable* y = b.as<HashTable>();
      if (x->live != y->live || x->test != y->test) return false;
      for (const auto& [k, v] : x->entries) {
        if (k.is_unbound()) continue;
        auto it = y->index.find(k);
        if (it == y->index.end()) return false;
        todo.push(v, y->entries[it->second].second);
      }
      return true;
    }
  }
  return false;
}

template <bool Equalp>
bool structurally_equal(Value a, Value b) {
  PairStack todo;
  for (;;) {
    if (a == b) {
      // equal
    } else if (a.is_cons() && b.is_cons()) {
      todo.push(a.as<Cons>()->cdr, b.as<Cons>()->cdr);
      a = a.as<Cons>()->car;
      b = b.as<Cons>()->car;
      continue;
    } else if (!atoms_match<Equalp>(a, b, todo)) {
      return false;
    }
    if (!todo.pop(a, b)) return true;
  }
}

inline size_t mix(uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ULL;
  x ^= x >> 33;
  return static_cast<size_t>(x);
}
inline size_t combine(size_t h, size_t x) { return h * 31 + x; }

size_t hash_eql(Value v) {
  if (is_float(v)) return mix(std::bit_cast<uint64_t>(float_of(v)));
  return mix(v.bits());
}

// Hash numbers so that 1 and 1.0 (which are equalp) collide.
size_t hash_number_equalp(Value v) {
  if (v.is_fixnum()) return mix(Value::fixnum(v.as_fixnum()).bits());
  double d = float_of(v);
  if (d >= -0x1p61 && d < 0x1p61 && d == std::floor(d)) {
    return mix(Value::fixnum(static_cast<int64_t>(d)).bits());
  }
  return mix(std::bit_cast<uint64_t>(d));
}

// Strings and vectors hash alike under equalp, since "ab" is equalp to #(#\a #\b).
constexpr int kMaxHashDepth = 8;
constexpr int kMaxHashNodes = 64;
constexpr size_t kMaxHashElements = 16;

template <bool Equalp>
size_t hash_structure(Value v, int depth, int& budget) {
  size_t h = 17;
  while (v.is_cons()) {
    if (--budget <= 0 || depth >= kMaxHashDepth) return combine(h, 7);
    h = combine(h, hash_structure<Equalp>(v.as<Cons>()->car, depth + 1, budget));
    v = v.as<Cons>()->cdr;
  }
  if (v.is_nil()) return combine(h, 3);
  if constexpr (Equalp) {
    if (v.is_number()) return combine(h, hash_number_equalp(v));
    if (v.is_char()) return combine(h, mix(Value::character(fold_char(v.as_char())).bits()));
    if (is_array(v)) {
      size_t n = seq_len(v);
      size_t sh = combine(5, n);
      for (size_t i = 0; i < n && i < kMaxHashElements; ++i) {
        sh = combine(sh, hash_structure<true>(seq_elt(v, i), depth + 1, budget));
      }
      return combine(h, sh);
    }
    if (v.is(Type::HashTable)) return combine(h, v.as<HashTable>()->live);
  } else if (v.is(Type::String)) {
    size_t sh = 5;
    for (unsigned char c : v.as<String>()->data) sh = combine(sh, c);
    return combine(h, sh);
  }
  return combine(h, hash_eql(v));
}

}  // namespace

bool eql(Value a, Value b) {
  if (a == b) return true;
  return is_float(a) && is_float(b) &&
         std::bit_cast<uint64_t>(float_of(a)) == std::bit_cast<uint64_t>(float_of(b));
}

bool equal(Ctx&, Value a, Value b) { return a == b || structurally_equal<false>(a, b); }
bool equalp(Ctx&, Value a, Value b) { return a == b || structurally_equal<true>(a, b); }

size_t ValueHasher::operator()(Value v) const {
  int budget = kMaxHashNodes;
  switch (test) {
    case HashTest::Eq:
      return mix(v.bits());
    case HashTest::Eql:
      return hash_eql(v);
    case HashTest::Equal:
      return hash_structure<false>(v, 0, budget);
    case HashTest::Equalp:
      return hash_structure<true>(v, 0, budget);
  }
  return 0;
}

bool ValueEqual::operator()(Value a, Value b) const {
  switch (test) {
    case HashTest::Eq:
      return a == b;
    case HashTest::Eql:
      return eql(a, b);
    case HashTest::Equal:
      return a == b || structurally_equal<false>(a, b);
    case HashTest::Equalp:
      return a == b || structurally_equal<true>(a, b);
  }
  return false;
}

}  // namespace arplan
