// Comparing and ordering sequences: search, mismatch, and sort/stable-sort, which are one
// stable merge sort. Elements and their keys are sorted in Lisp vectors on the value stack, so
// the predicate may allocate and collect freely; lists are sorted by rewriting their cars.
#include <string>
#include <utility>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"
#include "stdlib/registry.hpp"
#include "stdlib/sequence.hpp"

namespace arplan {

namespace {

constexpr std::initializer_list<Kw> kTwoSequenceKeys = {
    Kw::Test, Kw::TestNot, Kw::Key, Kw::FromEnd, Kw::Start1, Kw::End1, Kw::Start2, Kw::End2};

struct TwoSequences {
  Value a, b;  // indexable views, rooted by the caller's StackMark
  Bounds ba, bb;
};

TwoSequences views(Ctx& cx, const Value* args, const Keywords& kw) {
  TwoSequences s;
  s.a = cx.push(indexable(cx, args[0]));
  s.b = cx.push(indexable(cx, args[1]));
  s.ba = resolve_bounds(cx, kw.get(Kw::Start1), kw.get(Kw::End1), array_length(s.a));
  s.bb = resolve_bounds(cx, kw.get(Kw::Start2), kw.get(Kw::End2), array_length(s.b));
  return s;
}

// The index in SEQ2 where SEQ1 first (or last, with :from-end) occurs as a subsequence.
Value search_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, kTwoSequenceKeys);
  Matcher m(cx, kw);
  StackMark mark(cx);
  TwoSequences s = views(cx, a, kw);
  size_t len = s.ba.end - s.ba.start;
  if (s.bb.end - s.bb.start < len) return Value::nil();
  bool from_end = kw.get(Kw::FromEnd).truthy();
  size_t first = s.bb.start, last = s.bb.end - len;
  for (size_t k = 0; k <= last - first; ++k) {
    size_t at = from_end ? last - k : first + k;
    bool all = true;
    for (size_t i = 0; i < len && all; ++i) {
      all = m.match_both(cx, array_elt(s.a, s.ba.start + i), array_elt(s.b, at + i));
    }
    if (all) return Value::fixnum(static_cast<int64_t>(at));
  }
  return Value::nil();
}

// The index in SEQ1 of the first position where the two differ, or nil when they match.
Value mismatch_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, kTwoSequenceKeys);
  Matcher m(cx, kw);
  StackMark mark(cx);
  TwoSequences s = views(cx, a, kw);
  size_t la = s.ba.end - s.ba.start, lb = s.bb.end - s.bb.start;
  size_t common = la < lb ? la : lb;
  if (kw.get(Kw::FromEnd).truthy()) {
    for (size_t i = 0; i < common; ++i) {
      if (!m.match_both(cx, array_elt(s.a, s.ba.end - 1 - i), array_elt(s.b, s.bb.end - 1 - i))) {
        return Value::fixnum(static_cast<int64_t>(s.ba.end - i));
      }
    }
    return la == lb ? Value::nil() : Value::fixnum(static_cast<int64_t>(s.ba.end - common));
  }
  for (size_t i = 0; i < common; ++i) {
    if (!m.match_both(cx, array_elt(s.a, s.ba.start + i), array_elt(s.b, s.bb.start + i))) {
      return Value::fixnum(static_cast<int64_t>(s.ba.start + i));
    }
  }
  return la == lb ? Value::nil() : Value::fixnum(static_cast<int64_t>(s.ba.start + common));
}

// Bottom-up merge sort of items[] by keys[] (the same vector when there is no key). A later
// element moves ahead only when strictly less, which keeps the sort stable.
class MergeSort {
 public:
  MergeSort(Ctx& cx, Value pred, Value items, Value keys)
      : cx_(cx), pred_(pred), items_(items), keys_(keys) {}

  void run() {
    size_t n = items_.as<Vector>()->items.size();
    if (n < 2) return;
    Value& scratch_items = cx_.push(cx_.rt.make_vector(n));
    Value& scratch_keys = keys_ == items_ ? scratch_items : cx_.push(cx_.rt.make_vector(n));
    Value src_items = items_, src_keys = keys_;
    Value dst_items = scratch_items, dst_keys = scratch_keys;
    for (size_t width = 1; width < n; width *= 2) {
      for (size_t lo = 0; lo < n; lo += 2 * width) {
        size_t mid = lo + width < n ? lo + width : n;
        size_t hi = lo + 2 * width < n ? lo + 2 * width : n;
        merge(src_items, src_keys, dst_items, dst_keys, lo, mid, hi);
      }
      std::swap(src_items, dst_items);
      std::swap(src_keys, dst_keys);
    }
    if (src_items != items_) {
      items_.as<Vector>()->items = src_items.as<Vector>()->items;
    }
  }

 private:
  void merge(Value si, Value sk, Value di, Value dk, size_t lo, size_t mid, size_t hi) {
    auto& in = si.as<Vector>()->items;
    auto& in_keys = sk.as<Vector>()->items;
    auto& out = di.as<Vector>()->items;
    auto& out_keys = dk.as<Vector>()->items;
    bool keyed = si != sk;
    size_t i = lo, j = mid, k = lo;
    while (i < mid && j < hi) {
      bool take_right = call2(cx_, pred_, in_keys[j], in_keys[i]).truthy();
      size_t from = take_right ? j++ : i++;
      if (keyed) out_keys[k] = in_keys[from];
      out[k++] = in[from];
    }
    for (; i < mid; ++i, ++k) {
      if (keyed) out_keys[k] = in_keys[i];
      out[k] = in[i];
    }
    for (; j < hi; ++j, ++k) {
      if (keyed) out_keys[k] = in_keys[j];
      out[k] = in[j];
    }
  }

  Ctx& cx_;
  Value pred_, items_, keys_;
};

Value sort_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Key});
  Value seq = a[0];
  SeqKind kind = seq_kind(cx, seq);
  StackMark mark(cx);
  Value pred = cx.push(function_designator(cx, a[1]));
  Value key = Predicate::key_fn(cx, kw.get(Kw::Key));
  // A private copy of the elements, so the predicate cannot disturb the sort by mutating seq.
  Value items = cx.rt.make_vector(0);
  cx.push(items);
  auto& elems = items.as<Vector>()->items;
  if (kind == SeqKind::List) {
    list_length(cx, seq);
    for (Value p = seq; p.is_cons(); p = p.as<Cons>()->cdr) elems.push_back(p.as<Cons>()->car);
  } else {
    for (size_t i = 0; i < array_length(seq); ++i) elems.push_back(array_elt(seq, i));
  }
  Value keys = items;
  if (!key.is_nil()) {
    keys = cx.push(cx.rt.make_vector(elems.size()));
    for (size_t i = 0; i < elems.size(); ++i) {
      Value k = call1(cx, key, elems[i]);
      keys.as<Vector>()->items[i] = k;
    }
  }
  MergeSort(cx, pred, items, keys).run();
  const auto& sorted = items.as<Vector>()->items;
  switch (kind) {
    case SeqKind::List: {
      Value p = seq;
      for (size_t i = 0; i < sorted.size() && p.is_cons(); ++i, p = p.as<Cons>()->cdr) {
        p.as<Cons>()->car = sorted[i];
      }
      break;
    }
    case SeqKind::Vector: {
      auto& out = seq.as<Vector>()->items;
      for (size_t i = 0; i < sorted.size() && i < out.size(); ++i) out[i] = sorted[i];
      break;
    }
    case SeqKind::String: {
      std::string& out = seq.as<String>()->data;
      for (size_t i = 0; i < sorted.size() && i < out.size(); ++i)
        out[i] = string_byte(cx, sorted[i]);
      break;
    }
  }
  return seq;
}

}  // namespace

void register_sequence_order(Runtime& rt) {
  rt.define_native("search", search_, Arity::at_least(2),
                   "The index in SEQ2 where SEQ1 occurs, or nil (:test :key :from-end "
                   ":start1 :end1 :start2 :end2).");
  rt.define_native("mismatch", mismatch_, Arity::at_least(2),
                   "The index in SEQ1 where the sequences first differ, or nil.");
  rt.define_native("sort", sort_, Arity::at_least(2),
                   "Sorts a sequence in place by PRED (:key); stable, and returns the sequence.");
  rt.define_native("stable-sort", sort_, Arity::at_least(2),
                   "Sorts a sequence in place by PRED (:key), keeping equal elements in order.");
}

}  // namespace arplan
