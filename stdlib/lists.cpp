// Conses and lists: accessors, construction, the map family, association and property lists,
// lists as sets, and trees. Loops that call back into Lisp keep their walk position and the
// list they are building on the value stack, since the callback may collect garbage or cut
// the list being walked.
#include <string>
#include <utility>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"
#include "stdlib/list_builder.hpp"
#include "stdlib/registry.hpp"

namespace arplan {

namespace {

inline Value t(Ctx& cx) { return Value::object(cx.rt.sym.t); }
inline Value boolean(Ctx& cx, bool b) { return b ? t(cx) : Value::nil(); }

inline Value checked_car(Ctx& cx, Value v) {
  if (v.is_cons()) return v.as<Cons>()->car;
  if (!v.is_nil()) type_error(cx, v, "a list");
  return v;
}
inline Value checked_cdr(Ctx& cx, Value v) {
  if (v.is_cons()) return v.as<Cons>()->cdr;
  if (!v.is_nil()) type_error(cx, v, "a list");
  return v;
}
// Errors when a walk ended on something other than nil.
inline void check_proper_end(Ctx& cx, Value tail) {
  if (!tail.is_nil()) type_error(cx, tail, "a proper list");
}

Value cons_(Ctx& cx, const Value* a, int) { return cx.rt.cons(a[0], a[1]); }
Value car_(Ctx& cx, const Value* a, int) { return checked_car(cx, a[0]); }
Value cdr_(Ctx& cx, const Value* a, int) { return checked_cdr(cx, a[0]); }

// c[ad]{2,4}r: Path spells the letters between c and r; they apply right to left.
template <size_t N>
struct Path {
  constexpr Path(const char (&s)[N]) {  // NOLINT: implicit from a literal, for templates
    for (size_t i = 0; i < N; ++i) letters[i] = s[i];
  }
  char letters[N];
};
template <Path P>
Value cxr(Ctx& cx, const Value* a, int) {
  Value v = a[0];
  for (size_t i = sizeof(P.letters) - 1; i-- > 0;) {
    v = P.letters[i] == 'a' ? checked_car(cx, v) : checked_cdr(cx, v);
  }
  return v;
}

Value nthcdr_of(Ctx& cx, size_t n, Value list) {
  Value v = list;
  for (size_t i = 0; i < n && !v.is_nil(); ++i) v = checked_cdr(cx, v);
  return v;
}
template <size_t N>
Value nth_fixed(Ctx& cx, const Value* a, int) {
  return checked_car(cx, nthcdr_of(cx, N, a[0]));
}
Value nth_(Ctx& cx, const Value* a, int) {
  return checked_car(cx, nthcdr_of(cx, index_arg(cx, a[0]), a[1]));
}
Value nthcdr_(Ctx& cx, const Value* a, int) { return nthcdr_of(cx, index_arg(cx, a[0]), a[1]); }

Value last_(Ctx& cx, const Value* a, int n) {
  size_t k = n > 1 ? index_arg(cx, a[1]) : 1;
  Value lead = a[0], lag = a[0];
  if (!lead.is_list()) type_error(cx, lead, "a list");
  for (size_t i = 0; i < k && lead.is_cons(); ++i) lead = lead.as<Cons>()->cdr;
  while (lead.is_cons()) {
    lead = lead.as<Cons>()->cdr;
    lag = lag.as<Cons>()->cdr;
  }
  return lag;
}

Value butlast_(Ctx& cx, const Value* a, int n) {
  size_t k = n > 1 ? index_arg(cx, a[1]) : 1;
  if (!a[0].is_list()) type_error(cx, a[0], "a list");
  size_t len = 0;
  for (Value p = a[0]; p.is_cons(); p = p.as<Cons>()->cdr) ++len;
  StackMark mark(cx);
  ListBuilder out(cx);
  Value p = a[0];
  for (size_t i = 0; i + k < len; ++i, p = p.as<Cons>()->cdr) out.add(p.as<Cons>()->car);
  return out.finish();
}

Value list_(Ctx& cx, const Value* a, int n) { return vector_to_list(cx.rt, a, n); }
Value list_star(Ctx& cx, const Value* a, int n) {
  Value r = a[n - 1];
  for (int i = n - 1; i-- > 0;) r = cx.rt.cons(a[i], r);
  return r;
}

Value append_(Ctx& cx, const Value* a, int n) {
  if (n == 0) return Value::nil();
  StackMark mark(cx);
  ListBuilder out(cx);
  for (int i = 0; i + 1 < n; ++i) {
    list_length(cx, a[i]);  // rejects circular lists before copying without end
    Value p = a[i];
    for (; p.is_cons(); p = p.as<Cons>()->cdr) out.add(p.as<Cons>()->car);
    check_proper_end(cx, p);
  }
  return out.finish(a[n - 1]);
}

Value nconc_(Ctx& cx, const Value* a, int n) {
  Value result;
  Cons* tail = nullptr;
  for (int i = 0; i < n; ++i) {
    Value v = a[i];
    if (v.is_nil()) continue;
    if (tail) tail->cdr = v;
    if (!v.is_cons()) {
      if (i + 1 < n) type_error(cx, v, "a list");
      if (!tail) result = v;
      break;
    }
    if (!tail) result = v;
    Cons* c = v.as<Cons>();
    while (c->cdr.is_cons()) c = c->cdr.as<Cons>();
    tail = c;
  }
  return result;
}

Value revappend_(Ctx& cx, const Value* a, int) {
  Value r = a[1], p = a[0];
  for (; p.is_cons(); p = p.as<Cons>()->cdr) r = cx.rt.cons(p.as<Cons>()->car, r);
  check_proper_end(cx, p);
  return r;
}

Value copy_list_(Ctx& cx, const Value* a, int) {
  if (!a[0].is_list()) type_error(cx, a[0], "a list");
  StackMark mark(cx);
  ListBuilder out(cx);
  Value p = a[0];
  for (; p.is_cons(); p = p.as<Cons>()->cdr) out.add(p.as<Cons>()->car);
  return out.finish(p);  // a dotted list keeps its final atom
}

// Recurses on cars only, so long lists cost no C stack; deep car nesting is bounded by
// check_c_stack.
Value copy_tree_of(Ctx& cx, Value tree) {
  if (!tree.is_cons()) return tree;
  cx.check_c_stack();
  StackMark mark(cx);
  ListBuilder out(cx);
  Value p = tree;
  for (; p.is_cons(); p = p.as<Cons>()->cdr) out.add(copy_tree_of(cx, p.as<Cons>()->car));
  return out.finish(p);
}
Value copy_tree_(Ctx& cx, const Value* a, int) { return copy_tree_of(cx, a[0]); }

Value make_list_(Ctx& cx, const Value* a, int n) {
  size_t len = index_arg(cx, a[0]);
  Keywords kw(cx, a, n, 1, {Kw::InitialElement});
  Value fill = kw.get(Kw::InitialElement);
  cx.rt.reserve(cx, len * sizeof(Cons));
  Value r;
  for (size_t i = 0; i < len; ++i) r = cx.rt.cons(fill, r);
  return r;
}

Value list_length_(Ctx& cx, const Value* a, int) {
  size_t n = 0;
  Value fast = a[0], slow = a[0];
  for (;;) {
    for (int i = 0; i < 2; ++i) {
      if (fast.is_nil()) return Value::fixnum(static_cast<int64_t>(n));
      if (!fast.is_cons()) type_error(cx, a[0], "a proper list");
      fast = fast.as<Cons>()->cdr;
      ++n;
    }
    slow = slow.as<Cons>()->cdr;
    if (fast == slow) return Value::nil();  // circular
  }
}

Value ldiff_(Ctx& cx, const Value* a, int) {
  if (!a[0].is_list()) type_error(cx, a[0], "a list");
  StackMark mark(cx);
  ListBuilder out(cx);
  Value p = a[0];
  for (; p.is_cons() && !eql(p, a[1]); p = p.as<Cons>()->cdr) out.add(p.as<Cons>()->car);
  return out.finish(eql(p, a[1]) ? Value::nil() : p);
}
Value tailp_(Ctx& cx, const Value* a, int) {
  Value p = a[1];
  for (; p.is_cons(); p = p.as<Cons>()->cdr) {
    if (eql(p, a[0])) return t(cx);
  }
  return boolean(cx, eql(p, a[0]));
}

Value endp_(Ctx& cx, const Value* a, int) {
  if (!a[0].is_list()) type_error(cx, a[0], "a list");
  return boolean(cx, a[0].is_nil());
}

Value rplaca_(Ctx& cx, const Value* a, int) {
  as_cons(cx, a[0])->car = a[1];
  return a[0];
}
Value rplacd_(Ctx& cx, const Value* a, int) {
  as_cons(cx, a[0])->cdr = a[1];
  return a[0];
}
Value setcar_(Ctx& cx, const Value* a, int) { return as_cons(cx, a[0])->car = a[1]; }
Value setcdr_(Ctx& cx, const Value* a, int) { return as_cons(cx, a[0])->cdr = a[1]; }
Value setnth_(Ctx& cx, const Value* a, int) {
  size_t n = index_arg(cx, a[0]);
  Value cell = nthcdr_of(cx, n, a[1]);
  if (!cell.is_cons()) {
    signal_error(cx, cx.rt.sym.type_error,
                 "(setf nth): index " + std::to_string(n) + " is beyond the end of the list");
  }
  return cell.as<Cons>()->car = a[2];
}

// --- the map family. Kind: what is passed (elements or tails) and what is returned.
enum class MapKind { Car, CarIgnore, CarConc, List, ListIgnore, ListConc };

template <MapKind K>
Value map_lists(Ctx& cx, const Value* a, int n) {
  constexpr bool tails = K == MapKind::List || K == MapKind::ListIgnore || K == MapKind::ListConc;
  constexpr bool collect = K == MapKind::Car || K == MapKind::List;
  constexpr bool concat = K == MapKind::CarConc || K == MapKind::ListConc;
  Value fn = function_designator(cx, a[0]);
  int nlists = n - 1;
  StackMark mark(cx);
  Value& fn_slot = cx.push(fn);
  ListBuilder out(cx);
  Value& conc_tail = cx.push(Value::nil());  // last cons of the nconc'ed result so far
  Value& conc_head = cx.push(Value::nil());
  Value* pos = cx.sp;
  for (int i = 0; i < nlists; ++i) {
    if (!a[1 + i].is_list()) type_error(cx, a[1 + i], "a list");
    cx.push(a[1 + i]);
  }
  Value* argv = cx.sp;
  for (int i = 0; i < nlists; ++i) cx.push(Value::nil());
  for (;;) {
    for (int i = 0; i < nlists; ++i) {
      if (!pos[i].is_cons()) goto done;
    }
    for (int i = 0; i < nlists; ++i) {
      argv[i] = tails ? pos[i] : pos[i].as<Cons>()->car;
      pos[i] = pos[i].as<Cons>()->cdr;
    }
    {
      charge_step(cx);  // a circular list here is legal, so only the budget or Ctrl-C ends it
      Value r = cx.call(fn_slot, argv, nlists);
      if constexpr (collect) out.add(r);
      if constexpr (concat) {
        if (r.is_cons()) {
          if (conc_tail.is_cons()) {
            conc_tail.as<Cons>()->cdr = r;
          } else {
            conc_head = r;
          }
          Cons* c = r.as<Cons>();
          while (c->cdr.is_cons()) c = c->cdr.as<Cons>();
          conc_tail = Value::object(c);
        }
      }
    }
  }
done:
  if constexpr (collect) return out.finish();
  if constexpr (concat) return conc_head;
  return a[1];
}

// --- membership and association
template <class Test>
Value member_walk(Ctx& cx, Value list, Test test) {
  StackMark mark(cx);
  Value& p = cx.push(list);
  for (; p.is_cons(); p = p.as<Cons>()->cdr) {
    if (test(p.as<Cons>()->car)) return p;
  }
  check_proper_end(cx, p);
  return Value::nil();
}

Value member_(Ctx& cx, const Value* a, int n) {
  if (n == 2) {  // the default eql test, inline
    Value p = a[1];
    for (; p.is_cons(); p = p.as<Cons>()->cdr) {
      if (eql(p.as<Cons>()->car, a[0])) return p;
    }
    check_proper_end(cx, p);
    return Value::nil();
  }
  Keywords kw(cx, a, n, 2, {Kw::Test, Kw::TestNot, Kw::Key});
  Matcher m(cx, kw);
  return member_walk(cx, a[1], [&](Value e) { return m.match(cx, a[0], e); });
}
template <bool Negate>
Value member_if(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Key});
  Predicate pred(cx, a[0], Negate, kw.get(Kw::Key));
  return member_walk(cx, a[1], [&](Value e) { return pred(cx, e); });
}

// Walks an alist (skipping nil entries) for the first pair whose car (or cdr) passes `test`.
template <bool Cdr, class Test>
Value assoc_walk(Ctx& cx, Value alist, Test test) {
  StackMark mark(cx);
  Value& p = cx.push(alist);
  for (; p.is_cons(); p = p.as<Cons>()->cdr) {
    Value pair = p.as<Cons>()->car;
    if (pair.is_nil()) continue;
    if (!pair.is_cons()) type_error(cx, pair, "a cons in an association list");
    if (test(Cdr ? pair.as<Cons>()->cdr : pair.as<Cons>()->car)) return pair;
  }
  check_proper_end(cx, p);
  return Value::nil();
}

template <bool Cdr>
Value assoc_(Ctx& cx, const Value* a, int n) {
  if (n == 2) {
    Value p = a[1];
    for (; p.is_cons(); p = p.as<Cons>()->cdr) {
      Value pair = p.as<Cons>()->car;
      if (pair.is_cons() && eql(Cdr ? pair.as<Cons>()->cdr : pair.as<Cons>()->car, a[0])) {
        return pair;
      }
      if (!pair.is_list()) type_error(cx, pair, "a cons in an association list");
    }
    check_proper_end(cx, p);
    return Value::nil();
  }
  Keywords kw(cx, a, n, 2, {Kw::Test, Kw::TestNot, Kw::Key});
  Matcher m(cx, kw);
  return assoc_walk<Cdr>(cx, a[1], [&](Value e) { return m.match(cx, a[0], e); });
}
template <bool Cdr, bool Negate>
Value assoc_if(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Key});
  Predicate pred(cx, a[0], Negate, kw.get(Kw::Key));
  return assoc_walk<Cdr>(cx, a[1], [&](Value e) { return pred(cx, e); });
}

Value acons_(Ctx& cx, const Value* a, int) { return cx.rt.cons(cx.rt.cons(a[0], a[1]), a[2]); }
Value pairlis_(Ctx& cx, const Value* a, int n) {
  Value r = n > 2 ? a[2] : Value::nil();
  Value k = a[0], d = a[1];
  for (; k.is_cons() && d.is_cons(); k = k.as<Cons>()->cdr, d = d.as<Cons>()->cdr) {
    r = cx.rt.cons(cx.rt.cons(k.as<Cons>()->car, d.as<Cons>()->car), r);
  }
  if (!k.is_nil() || !d.is_nil()) {
    signal_error(cx, cx.rt.sym.type_error, "pairlis: the key and data lists differ in length");
  }
  return r;
}

// The cons whose car is `indicator` in a property list, or nil.
Value plist_cell(Ctx& cx, Value plist, Value indicator) {
  Value p = plist;
  for (; p.is_cons(); p = p.as<Cons>()->cdr) {
    Value rest = p.as<Cons>()->cdr;
    if (!rest.is_cons()) type_error(cx, plist, "a property list of even length");
    if (p.as<Cons>()->car == indicator) return p;
    p = rest;
  }
  check_proper_end(cx, p);
  return Value::nil();
}
Value getf_(Ctx& cx, const Value* a, int n) {
  Value cell = plist_cell(cx, a[0], a[1]);
  if (cell.is_nil()) return n > 2 ? a[2] : Value::nil();
  return cell.as<Cons>()->cdr.as<Cons>()->car;
}
// (setf getf) helper: stores into the plist and returns the plist, which is new when the
// indicator was absent; the setf expansion assigns it back to the place.
Value putf_(Ctx& cx, const Value* a, int) {
  Value cell = plist_cell(cx, a[0], a[1]);
  if (cell.is_nil()) return cx.rt.cons(a[1], cx.rt.cons(a[2], a[0]));
  cell.as<Cons>()->cdr.as<Cons>()->car = a[2];
  return a[0];
}

// --- lists as sets
// `keyed_item` may be a fresh result of the :key function, so it is rooted too.
bool in_list(Ctx& cx, const Matcher& m, Value keyed_item, Value list) {
  StackMark mark(cx);
  Value& item = cx.push(keyed_item);
  Value& p = cx.push(list);
  for (; p.is_cons(); p = p.as<Cons>()->cdr) {
    if (m.match(cx, item, p.as<Cons>()->car)) return true;
  }
  check_proper_end(cx, p);
  return false;
}

enum class SetOp { Intersection, Difference, Union };

template <SetOp Op>
Value set_op(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Test, Kw::TestNot, Kw::Key});
  Matcher m(cx, kw);
  StackMark mark(cx);
  ListBuilder out(cx);
  Value& p = cx.push(a[0]);
  for (; p.is_cons(); p = p.as<Cons>()->cdr) {
    Value x = p.as<Cons>()->car;
    if (Op == SetOp::Union || in_list(cx, m, m.key(cx, x), a[1]) == (Op == SetOp::Intersection)) {
      out.add(x);
    }
  }
  check_proper_end(cx, p);
  if constexpr (Op == SetOp::Union) {
    for (p = a[1]; p.is_cons(); p = p.as<Cons>()->cdr) {
      Value y = p.as<Cons>()->car;
      if (!in_list(cx, m, m.key(cx, y), a[0])) out.add(y);
    }
    check_proper_end(cx, p);
  }
  return out.finish();
}

Value subsetp_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Test, Kw::TestNot, Kw::Key});
  Matcher m(cx, kw);
  StackMark mark(cx);
  Value& p = cx.push(a[0]);
  for (; p.is_cons(); p = p.as<Cons>()->cdr) {
    if (!in_list(cx, m, m.key(cx, p.as<Cons>()->car), a[1])) return Value::nil();
  }
  check_proper_end(cx, p);
  return t(cx);
}

Value adjoin_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Test, Kw::TestNot, Kw::Key});
  Matcher m(cx, kw);
  if (in_list(cx, m, m.key(cx, a[0]), a[1])) return a[1];
  return cx.rt.cons(a[0], a[1]);
}

// --- trees. `replacement(node, &out)` says whether a node is replaced, and by what.
template <class Replace>
Value map_tree(Ctx& cx, Value tree, Replace& replacement) {
  cx.check_c_stack();
  StackMark mark(cx);
  Value& node = cx.push(tree);
  Value& with = cx.push(Value::nil());
  ListBuilder out(cx);
  for (;;) {
    if (replacement(node, with)) return out.finish(with);
    if (!node.is_cons()) return out.finish(node);
    out.add(map_tree(cx, node.as<Cons>()->car, replacement));
    node = node.as<Cons>()->cdr;
  }
}

Value subst_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 3, {Kw::Test, Kw::TestNot, Kw::Key});
  Matcher m(cx, kw);
  auto replace = [&](Value node, Value& with) {
    if (!m.match(cx, a[1], node)) return false;
    with = a[0];
    return true;
  };
  return map_tree(cx, a[2], replace);
}
template <bool Negate>
Value subst_if(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 3, {Kw::Key});
  Predicate pred(cx, a[1], Negate, kw.get(Kw::Key));
  auto replace = [&](Value node, Value& with) {
    if (!pred(cx, node)) return false;
    with = a[0];
    return true;
  };
  return map_tree(cx, a[2], replace);
}
Value sublis_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Test, Kw::TestNot, Kw::Key});
  Value test = kw.get(Kw::Test, kw.get(Kw::TestNot));
  Matcher m(cx, test, kw.has(Kw::TestNot), Value::nil());
  Value key = Predicate::key_fn(cx, kw.get(Kw::Key));
  auto replace = [&](Value node, Value& with) {
    Value k = key.is_nil() ? node : call1(cx, key, node);
    StackMark mark(cx);
    Value& keyed = cx.push(k);
    Value pair = assoc_walk<false>(cx, a[0], [&](Value e) { return m.test(cx, keyed, e); });
    if (pair.is_nil()) return false;
    with = pair.as<Cons>()->cdr;
    return true;
  };
  return map_tree(cx, a[1], replace);
}

bool trees_equal(Ctx& cx, const Matcher& m, Value x, Value y) {
  cx.check_c_stack();
  while (x.is_cons() && y.is_cons()) {
    if (!trees_equal(cx, m, x.as<Cons>()->car, y.as<Cons>()->car)) return false;
    x = x.as<Cons>()->cdr;
    y = y.as<Cons>()->cdr;
  }
  if (x.is_cons() || y.is_cons()) return false;
  return m.test(cx, x, y);
}
Value tree_equal_(Ctx& cx, const Value* a, int n) {
  Keywords kw(cx, a, n, 2, {Kw::Test, Kw::TestNot});
  Matcher m(cx, kw);
  return boolean(cx, trees_equal(cx, m, a[0], a[1]));
}

}  // namespace

void register_lists(Runtime& rt) {
  rt.define_native("cons", cons_, 2, "A new cons of CAR and CDR.");
  rt.define_native("car", car_, 1, "The first element of a list (nil for nil).");
  rt.define_native("cdr", cdr_, 1, "The list after its first element (nil for nil).");
  rt.define_native("first", car_, 1, "The first element of a list.");
  rt.define_native("rest", cdr_, 1, "The list after its first element.");
  rt.define_native("caar", cxr<"aa">, 1, "(car (car x))");
  rt.define_native("cadr", cxr<"ad">, 1, "(car (cdr x))");
  rt.define_native("cdar", cxr<"da">, 1, "(cdr (car x))");
  rt.define_native("cddr", cxr<"dd">, 1, "(cdr (cdr x))");
  rt.define_native("caaar", cxr<"aaa">, 1, "(car (car (car x)))");
  rt.define_native("caadr", cxr<"aad">, 1, "(car (car (cdr x)))");
  rt.define_native("cadar", cxr<"ada">, 1, "(car (cdr (car x)))");
  rt.define_native("caddr", cxr<"add">, 1, "(car (cdr (cdr x)))");
  rt.define_native("cdaar", cxr<"daa">, 1, "(cdr (car (car x)))");
  rt.define_native("cdadr", cxr<"dad">, 1, "(cdr (car (cdr x)))");
  rt.define_native("cddar", cxr<"dda">, 1, "(cdr (cdr (car x)))");
  rt.define_native("cdddr", cxr<"ddd">, 1, "(cdr (cdr (cdr x)))");
  rt.define_native("cadddr", cxr<"addd">, 1, "(car (cdr (cdr (cdr x))))");
  rt.define_native("cddddr", cxr<"dddd">, 1, "(cdr (cdr (cdr (cdr x))))");
  rt.define_native("second", nth_fixed<1>, 1, "The second element of a list.");
  rt.define_native("third", nth_fixed<2>, 1, "The third element of a list.");
  rt.define_native("fourth", nth_fixed<3>, 1, "The fourth element of a list.");
  rt.define_native("fifth", nth_fixed<4>, 1, "The fifth element of a list.");
  rt.define_native("sixth", nth_fixed<5>, 1, "The sixth element of a list.");
  rt.define_native("seventh", nth_fixed<6>, 1, "The seventh element of a list.");
  rt.define_native("eighth", nth_fixed<7>, 1, "The eighth element of a list.");
  rt.define_native("ninth", nth_fixed<8>, 1, "The ninth element of a list.");
  rt.define_native("tenth", nth_fixed<9>, 1, "The tenth element of a list.");
  rt.define_native("nth", nth_, 2, "(nth N LIST): the element at index N, or nil past the end.");
  rt.define_native("nthcdr", nthcdr_, 2, "(nthcdr N LIST): LIST after N cdrs.");
  rt.define_native("last", last_, Arity(1, 2), "The last cons (or last N conses) of a list.");
  rt.define_native("butlast", butlast_, Arity(1, 2),
                   "A copy of a list without its last N elements.");
  rt.define_native("list", list_, Arity::at_least(0), "A new list of the arguments.");
  rt.define_native("list*", list_star, Arity::at_least(1),
                   "Like list, but the last argument becomes the tail.");
  rt.define_native("append", append_, Arity::at_least(0),
                   "Concatenated copies of the lists; the last one is shared, not copied.");
  rt.define_native("nconc", nconc_, Arity::at_least(0), "Destructively concatenates lists.");
  rt.define_native("revappend", revappend_, 2, "(append (reverse X) Y), without the copy of X.");
  rt.define_native("copy-list", copy_list_, 1, "A copy of a list's spine.");
  rt.define_native("copy-tree", copy_tree_, 1, "A copy of a tree of conses.");
  rt.define_native("make-list", make_list_, Arity::at_least(1),
                   "(make-list N &key initial-element): a list of N elements.");
  rt.define_native("list-length", list_length_, 1,
                   "The length of a proper list, or nil for a circular one.");
  rt.define_native("ldiff", ldiff_, 2, "A copy of LIST up to the tail OBJECT.");
  rt.define_native("tailp", tailp_, 2, "True when OBJECT is a tail of LIST.");
  rt.define_native("endp", endp_, 1, "True for nil, false for a cons; errors otherwise.");
  rt.define_native("rplaca", rplaca_, 2, "Sets the car of a cons; returns the cons.");
  rt.define_native("rplacd", rplacd_, 2, "Sets the cdr of a cons; returns the cons.");
  rt.define_native("%setcar", setcar_, 2, "(setf car): (%setcar CONS VALUE) returns VALUE.");
  rt.define_native("%setcdr", setcdr_, 2, "(setf cdr): (%setcdr CONS VALUE) returns VALUE.");
  rt.define_native("%setnth", setnth_, 3, "(setf nth): (%setnth N LIST VALUE) returns VALUE.");
  rt.define_native("mapcar", map_lists<MapKind::Car>, Arity::at_least(2),
                   "The list of FN applied to successive elements of the lists.");
  rt.define_native("mapc", map_lists<MapKind::CarIgnore>, Arity::at_least(2),
                   "Like mapcar, for effect; returns the first list.");
  rt.define_native("mapcan", map_lists<MapKind::CarConc>, Arity::at_least(2),
                   "Like mapcar, but nconcs the results.");
  rt.define_native("maplist", map_lists<MapKind::List>, Arity::at_least(2),
                   "The list of FN applied to successive tails of the lists.");
  rt.define_native("mapl", map_lists<MapKind::ListIgnore>, Arity::at_least(2),
                   "Like maplist, for effect; returns the first list.");
  rt.define_native("mapcon", map_lists<MapKind::ListConc>, Arity::at_least(2),
                   "Like maplist, but nconcs the results.");
  rt.define_native("member", member_, Arity::at_least(2),
                   "The tail of LIST starting with ITEM (:test :test-not :key), or nil.");
  rt.define_native("member-if", member_if<false>, Arity::at_least(2),
                   "The tail of LIST starting with an element satisfying PRED (:key).");
  rt.define_native("member-if-not", member_if<true>, Arity::at_least(2),
                   "The tail of LIST starting with an element failing PRED (:key).");
  rt.define_native("assoc", assoc_<false>, Arity::at_least(2),
                   "The first pair of ALIST whose car matches ITEM (:test :test-not :key).");
  rt.define_native("rassoc", assoc_<true>, Arity::at_least(2),
                   "The first pair of ALIST whose cdr matches ITEM (:test :test-not :key).");
  rt.define_native("assoc-if", assoc_if<false, false>, Arity::at_least(2),
                   "The first pair whose car satisfies PRED.");
  rt.define_native("assoc-if-not", assoc_if<false, true>, Arity::at_least(2),
                   "The first pair whose car fails PRED.");
  rt.define_native("rassoc-if", assoc_if<true, false>, Arity::at_least(2),
                   "The first pair whose cdr satisfies PRED.");
  rt.define_native("acons", acons_, 3,
                   "(acons KEY DATUM ALIST): ALIST with (KEY . DATUM) in front.");
  rt.define_native("pairlis", pairlis_, Arity(2, 3),
                   "An alist pairing KEYS with DATA, in front of an optional ALIST.");
  rt.define_native("getf", getf_, Arity(2, 3),
                   "(getf PLIST INDICATOR &optional DEFAULT): the property's value.");
  rt.define_native("%putf", putf_, 3,
                   "(setf getf): (%putf PLIST INDICATOR VALUE) returns the updated plist.");
  rt.define_native("intersection", set_op<SetOp::Intersection>, Arity::at_least(2),
                   "Elements of LIST1 that are also in LIST2 (:test :test-not :key).");
  rt.define_native("set-difference", set_op<SetOp::Difference>, Arity::at_least(2),
                   "Elements of LIST1 that are not in LIST2 (:test :test-not :key).");
  rt.define_native("union", set_op<SetOp::Union>, Arity::at_least(2),
                   "Elements in either list, each once if the lists had no duplicates.");
  rt.define_native("subsetp", subsetp_, Arity::at_least(2),
                   "True when every element of LIST1 is in LIST2 (:test :test-not :key).");
  rt.define_native("adjoin", adjoin_, Arity::at_least(2),
                   "LIST with ITEM in front, unless it is already a member.");
  rt.define_native("subst", subst_, Arity::at_least(3),
                   "(subst NEW OLD TREE): TREE with subtrees matching OLD replaced by NEW.");
  rt.define_native("subst-if", subst_if<false>, Arity::at_least(3),
                   "(subst-if NEW PRED TREE): replaces subtrees satisfying PRED.");
  rt.define_native("subst-if-not", subst_if<true>, Arity::at_least(3),
                   "(subst-if-not NEW PRED TREE): replaces subtrees failing PRED.");
  rt.define_native("sublis", sublis_, Arity::at_least(2),
                   "(sublis ALIST TREE): TREE with subtrees found as keys in ALIST replaced.");
  rt.define_native("tree-equal", tree_equal_, Arity::at_least(2),
                   "True when two trees have the same shape and matching leaves (:test).");
}

}  // namespace arplan
