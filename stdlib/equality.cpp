// The equality natives (eq, eql, equal, equalp, identity) over runtime/equality.cpp.
#include "runtime/runtime.hpp"
#include "stdlib/registry.hpp"

namespace arplan {

namespace natives {
namespace {
inline Value boolean(Ctx& cx, bool b) { return b ? Value::object(cx.rt.sym.t) : Value::nil(); }
}  // namespace

Value eq(Ctx& cx, const Value* a, int) { return boolean(cx, a[0] == a[1]); }
Value eql(Ctx& cx, const Value* a, int) { return boolean(cx, arplan::eql(a[0], a[1])); }
Value equal(Ctx& cx, const Value* a, int) { return boolean(cx, arplan::equal(cx, a[0], a[1])); }
Value equalp(Ctx& cx, const Value* a, int) { return boolean(cx, arplan::equalp(cx, a[0], a[1])); }
Value identity(Ctx&, const Value* a, int) { return a[0]; }
}  // namespace natives

void register_equality(Runtime& rt) {
  rt.define_native("eq", natives::eq, 2, "True when the two arguments are the same object.");
  rt.define_native("eql", natives::eql, 2,
                   "True when eq, or the same number of the same type, or the same character.");
  rt.define_native("equal", natives::equal, 2,
                   "Structural equality: conses by their elements, strings by content.");
  rt.define_native("equalp", natives::equalp, 2,
                   "Like equal, but case-insensitive, numbers by =, and arrays and hash tables "
                   "by their elements.");
  rt.define_native("identity", natives::identity, 1, "Returns its argument.");
}

}  // namespace arplan
