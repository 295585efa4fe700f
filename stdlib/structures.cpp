// defstruct's primitives: instances are vectors flagged as structures, whose first item is the
// type name, so accessors are an index and a type check.
#include "runtime/runtime.hpp"
#include "stdlib/registry.hpp"

namespace arplan {

namespace {

Vector* as_structure(Ctx& cx, Value x, Value type) {
  if (!x.is(Type::Vector) || !x.as<Vector>()->is_structure() || !(x.as<Vector>()->items[0] == type))
    type_error(cx, x, "a structure of type " + std::string(symbol_name(type)));
  return x.as<Vector>();
}

size_t slot_index(Ctx& cx, Vector* s, Value index) {
  int64_t i = as_fixnum(cx, index);
  if (i < 1 || static_cast<size_t>(i) >= s->items.size()) type_error(cx, index, "a slot index");
  return static_cast<size_t>(i);
}

// (%make-struct 'name slot-values...)
Value make_struct(Ctx& cx, const Value* args, int nargs) {
  Value v = cx.rt.make_vector(static_cast<size_t>(nargs));
  auto* s = v.as<Vector>();
  s->flags |= Vector::kStructure;
  for (int i = 0; i < nargs; ++i) s->items[static_cast<size_t>(i)] = args[i];
  return v;
}

// (%struct-typep x 'name)
Value struct_typep(Ctx& cx, const Value* args, int) {
  Value x = args[0];
  bool yes =
      x.is(Type::Vector) && x.as<Vector>()->is_structure() && x.as<Vector>()->items[0] == args[1];
  return yes ? Value::object(cx.rt.sym.t) : Value::nil();
}

// (%struct-ref x 'name index)
Value struct_ref(Ctx& cx, const Value* args, int) {
  Vector* s = as_structure(cx, args[0], args[1]);
  return s->items[slot_index(cx, s, args[2])];
}

// (%struct-set x 'name index value) => value
Value struct_set(Ctx& cx, const Value* args, int) {
  Vector* s = as_structure(cx, args[0], args[1]);
  s->items[slot_index(cx, s, args[2])] = args[3];
  return args[3];
}

// (%copy-struct x 'name)
Value copy_struct(Ctx& cx, const Value* args, int) {
  Vector* s = as_structure(cx, args[0], args[1]);
  std::vector<Value> items = s->items;
  return make_struct(cx, items.data(), static_cast<int>(items.size()));
}

}  // namespace

void register_structures(Runtime& rt) {
  rt.define_native("%make-struct", make_struct, Arity::at_least(1), "Makes a structure instance.");
  rt.define_native("%struct-typep", struct_typep, 2, "Whether x is a structure of the type.");
  rt.define_native("%struct-ref", struct_ref, 3, "Reads a structure slot.");
  rt.define_native("%struct-set", struct_set, 4, "Writes a structure slot.");
  rt.define_native("%copy-struct", copy_struct, 2, "Copies a structure instance.");
}

}  // namespace arplan
