// Hash tables of the four standard tests. Entries live in insertion order in a vector (the
// index maps a key to its slot), so maphash walks a table the same way on every run; removal
// leaves a hole that a later insertion compacts away once holes outnumber live entries.
#include <string>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"
#include "stdlib/registry.hpp"

namespace arplan {

namespace {

inline Value t(Ctx& cx) { return Value::object(cx.rt.sym.t); }
inline Value boolean(Ctx& cx, bool b) { return b ? t(cx) : Value::nil(); }

HashTable* as_table(Ctx& cx, Value v) {
  if (!v.is(Type::HashTable)) type_error(cx, v, "a hash table");
  return v.as<HashTable>();
}

HashTest test_of(Ctx& cx, Value spec) {
  if (spec.is_nil()) return HashTest::Eql;
  if (spec.is(Type::Native)) {
    NativeFn fn = spec.as<Native>()->fn;
    if (fn == natives::eq) return HashTest::Eq;
    if (fn == natives::eql) return HashTest::Eql;
    if (fn == natives::equal) return HashTest::Equal;
    if (fn == natives::equalp) return HashTest::Equalp;
  } else if (spec.is(Type::Symbol)) {
    std::string_view name = symbol_name(spec);
    if (name == "eq") return HashTest::Eq;
    if (name == "eql") return HashTest::Eql;
    if (name == "equal") return HashTest::Equal;
    if (name == "equalp") return HashTest::Equalp;
  }
  type_error(cx, spec, "a hash table test (eq, eql, equal or equalp)");
}

// Drops the holes left by remhash and renumbers the index.
void compact(HashTable* h) {
  size_t out = 0;
  for (size_t i = 0; i < h->entries.size(); ++i) {
    if (h->entries[i].first.is_unbound()) continue;
    h->entries[out] = h->entries[i];
    h->index[h->entries[out].first] = static_cast<uint32_t>(out);
    ++out;
  }
  h->entries.resize(out);
}

Value make_hash_table_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 0, {Kw::Test, Kw::Size});
  Value table = cx.rt.make_hash_table(test_of(cx, kw.get(Kw::Test)));
  if (kw.get(Kw::Size).truthy()) {
    size_t size = index_arg(cx, kw.get(Kw::Size));
    if (size > (size_t{1} << 24)) size = size_t{1} << 24;  // a hint, not a promise
    table.as<HashTable>()->index.reserve(size);
    table.as<HashTable>()->entries.reserve(size);
  }
  return table;
}

Value gethash_(Ctx& cx, const Value* a, int n) {
  HashTable* h = as_table(cx, a[1]);
  auto it = h->index.find(a[0]);
  bool found = it != h->index.end();
  Value v = found ? h->entries[it->second].second : (n > 2 ? a[2] : Value::nil());
  cx.mv[0] = v;
  cx.mv[1] = boolean(cx, found);
  cx.mv_count = 2;
  return v;
}

Value puthash_(Ctx& cx, const Value* a, int) {
  HashTable* h = as_table(cx, a[1]);
  auto it = h->index.find(a[0]);
  if (it != h->index.end()) {
    h->entries[it->second].second = a[2];
    return a[2];
  }
  size_t holes = h->entries.size() - h->live;
  if (holes > 8 && holes > h->live) compact(h);
  if (h->entries.size() >= UINT32_MAX) {
    signal_error(cx, cx.rt.sym.heap_exhausted, "hash table too large");
  }
  h->index.emplace(a[0], static_cast<uint32_t>(h->entries.size()));
  h->entries.emplace_back(a[0], a[2]);
  ++h->live;
  cx.rt.heap().note_external(sizeof(std::pair<Value, Value>) + 2 * sizeof(void*));
  return a[2];
}

Value remhash_(Ctx& cx, const Value* a, int) {
  HashTable* h = as_table(cx, a[1]);
  auto it = h->index.find(a[0]);
  if (it == h->index.end()) return Value::nil();
  auto& entry = h->entries[it->second];
  entry.first = Value::unbound();
  entry.second = Value::nil();
  h->index.erase(it);
  --h->live;
  return t(cx);
}

Value clrhash_(Ctx& cx, const Value* a, int) {
  HashTable* h = as_table(cx, a[0]);
  h->entries.clear();
  h->index.clear();
  h->live = 0;
  return a[0];
}

// Calls FN on each entry in insertion order. The key and value are copied onto the value stack
// first: FN may remhash the entry, and the collector may run, while it is in use. Entries
// added during the walk are visited too; Common Lisp leaves that undefined.
Value maphash_(Ctx& cx, const Value* a, int) {
  StackMark mark(cx);
  Value& fn = cx.push(function_designator(cx, a[0]));
  HashTable* h = as_table(cx, a[1]);
  Value* argv = &cx.push(Value::nil());
  cx.push(Value::nil());
  for (size_t i = 0; i < h->entries.size(); ++i) {
    if (h->entries[i].first.is_unbound()) continue;
    argv[0] = h->entries[i].first;
    argv[1] = h->entries[i].second;
    cx.call(fn, argv, 2);
  }
  return Value::nil();
}

Value hash_table_count_(Ctx& cx, const Value* a, int) {
  return Value::fixnum(static_cast<int64_t>(as_table(cx, a[0])->live));
}
Value hash_table_size_(Ctx& cx, const Value* a, int) {
  HashTable* h = as_table(cx, a[0]);
  return Value::fixnum(
      static_cast<int64_t>(h->entries.capacity() > 16 ? h->entries.capacity() : 16));
}
Value hash_table_p_(Ctx& cx, const Value* a, int) { return boolean(cx, a[0].is(Type::HashTable)); }
Value hash_table_test_(Ctx& cx, const Value* a, int) {
  switch (as_table(cx, a[0])->test) {
    case HashTest::Eq:
      return Value::object(cx.rt.intern("eq"));
    case HashTest::Eql:
      return Value::object(cx.rt.intern("eql"));
    case HashTest::Equal:
      return Value::object(cx.rt.intern("equal"));
    case HashTest::Equalp:
      return Value::object(cx.rt.intern("equalp"));
  }
  return Value::nil();
}
Value sxhash_(Ctx&, const Value* a, int) {
  size_t h = ValueHasher{HashTest::Equal}(a[0]);
  return Value::fixnum(static_cast<int64_t>(h & static_cast<size_t>(kFixnumMax)));
}

}  // namespace

void register_hash_tables(Runtime& rt) {
  rt.define_native("make-hash-table", make_hash_table_, Arity::at_least(0),
                   "A new hash table (:test eq, eql, equal or equalp, as a symbol or function; "
                   ":size).");
  rt.define_native("gethash", gethash_, Arity(2, 3),
                   "(gethash KEY TABLE &optional DEFAULT): the value and whether it was found.");
  rt.define_native("%puthash", puthash_, 3,
                   "(setf gethash): (%puthash KEY TABLE VALUE) returns VALUE.");
  rt.define_native("remhash", remhash_, 2, "Removes KEY from TABLE; true if it was there.");
  rt.define_native("clrhash", clrhash_, 1, "Removes every entry; returns the table.");
  rt.define_native("maphash", maphash_, 2,
                   "Calls FN with each key and value, in insertion order; returns nil.");
  rt.define_native("hash-table-count", hash_table_count_, 1, "The number of entries.");
  rt.define_native("hash-table-size", hash_table_size_, 1, "The current capacity, a hint.");
  rt.define_native("hash-table-p", hash_table_p_, 1, "True for a hash table.");
  rt.define_native("hash-table-test", hash_table_test_, 1,
                   "The table's test, as a symbol: eq, eql, equal or equalp.");
  rt.define_native("sxhash", sxhash_, 1, "A non-negative hash code consistent with equal.");
}

}  // namespace arplan
