// Lisp values: a tagged 64-bit word, and the layouts of the heap objects it can point to.
// Immediates (nil, fixnums, characters, the unbound marker) are never boxed; everything else
// lives in the GC heap (heap.hpp) and starts with an Object header.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace arplan {

enum class Type : uint8_t {
  Free = 0,  // a swept slot on a free list
  Cons,
  Symbol,
  String,
  Float,
  Vector,
  HashTable,
  Closure,
  Native,
  Code,
  Box,
  Condition,
  Stream,
  Foreign,
};

struct Object {
  Type type;
  uint8_t marked = 0;
  uint8_t size_class = 0;  // heap bookkeeping; kLargeObject for separately allocated objects
  uint8_t flags = 0;       // type-specific
  uint32_t aux = 0;        // type-specific
};

// Word layout, by the low three bits:
//   ..000  pointer to an Object (the all-zero word is nil)
//   ...1   fixnum, 63-bit two's complement in the upper bits
//   ..010  character, code point in the upper bits
//   ..110  special markers (unbound)
class Value {
 public:
  constexpr Value() = default;  // nil
  static constexpr Value nil() { return Value(); }
  static constexpr Value fixnum(int64_t n) {
    return from_bits((static_cast<uint64_t>(n) << 1) | 1);
  }
  static constexpr Value character(uint32_t code) {
    return from_bits((static_cast<uint64_t>(code) << 3) | 2);
  }
  static constexpr Value unbound() { return from_bits(6); }
  static Value object(const Object* o) { return from_bits(reinterpret_cast<uint64_t>(o)); }
  static constexpr Value from_bits(uint64_t b) {
    Value v;
    v.bits_ = b;
    return v;
  }

  constexpr uint64_t bits() const { return bits_; }
  constexpr bool is_nil() const { return bits_ == 0; }
  constexpr bool truthy() const { return bits_ != 0; }
  constexpr bool is_fixnum() const { return bits_ & 1; }
  constexpr int64_t as_fixnum() const { return static_cast<int64_t>(bits_) >> 1; }
  constexpr bool is_char() const { return (bits_ & 7) == 2; }
  constexpr uint32_t as_char() const { return static_cast<uint32_t>(bits_ >> 3); }
  constexpr bool is_unbound() const { return bits_ == 6; }
  constexpr bool is_object() const { return (bits_ & 7) == 0 && bits_ != 0; }
  Object* as_object() const { return reinterpret_cast<Object*>(bits_); }
  bool is(Type t) const { return is_object() && as_object()->type == t; }
  bool is_cons() const { return is(Type::Cons); }
  bool is_list() const { return is_nil() || is_cons(); }
  bool is_symbol() const { return is_nil() || is(Type::Symbol); }  // nil is a symbol too
  bool is_number() const { return is_fixnum() || is(Type::Float); }

  template <class T>
  T* as() const {
    return static_cast<T*>(as_object());
  }

  friend constexpr bool operator==(Value a, Value b) { return a.bits_ == b.bits_; }  // eq

 private:
  uint64_t bits_ = 0;
};

constexpr int64_t kFixnumMax = (int64_t{1} << 61) - 1;
constexpr int64_t kFixnumMin = -(int64_t{1} << 61);
constexpr bool fits_fixnum(int64_t n) { return n >= kFixnumMin && n <= kFixnumMax; }

// Where a form was read: file (interned by the Runtime), 1-based line and column.
struct SourcePos {
  const std::string* file = nullptr;
  uint32_t line = 0, col = 0;
  bool known() const { return file != nullptr; }
};

struct Cons : Object {
  Value car, cdr;
};

// Symbols are interned once and never collected (gensyms are uninterned and can be).
struct Symbol : Object {
  static constexpr uint8_t kSpecial = 1;   // defvar/defparameter: let binds dynamically
  static constexpr uint8_t kConstant = 2;  // t, keywords, defconstant
  static constexpr uint8_t kKeyword = 4;
  static constexpr uint8_t kInterned = 8;
  Value value = Value::unbound();  // global value; functions live here too (a Lisp-1)
  Value macro;                     // macro expander function, or nil
  Value plist;
  std::string name;
  uint8_t special_form = 0;  // nonzero for the evaluator's special operators
  bool is_special() const { return flags & kSpecial; }
  bool is_constant() const { return flags & kConstant; }
  bool is_keyword() const { return flags & kKeyword; }
};

struct String : Object {
  std::string data;  // bytes; characters are bytes (UTF-8 passes through untouched)
};

struct Float : Object {
  double value;
};

struct Vector : Object {
  static constexpr uint8_t kStructure = 0x80;  // a defstruct instance: items[0] names its type
  std::vector<Value> items;                    // size() is the fill pointer
  bool is_structure() const { return flags & kStructure; }
};

enum class HashTest : uint8_t { Eq, Eql, Equal, Equalp };

struct ValueHasher {
  HashTest test;
  size_t operator()(Value v) const;
};
struct ValueEqual {
  HashTest test;
  bool operator()(Value a, Value b) const;
};

// Iteration follows insertion order, so traces that walk a table are the same on every run
// whatever the addresses of its keys.
struct HashTable : Object {
  explicit HashTable(HashTest t) : test(t), index(16, ValueHasher{t}, ValueEqual{t}) {}
  HashTest test;
  std::vector<std::pair<Value, Value>> entries;  // a removed entry's key is Value::unbound()
  std::unordered_map<Value, uint32_t, ValueHasher, ValueEqual> index;
  size_t live = 0;
};

struct CodeBody;  // the analysed node tree of one lambda (eval.hpp)

struct Code : Object {
  CodeBody* body = nullptr;      // owned; freed when the Code object is swept
  std::vector<Value> constants;  // every Value the node tree refers to, so the GC sees them
  Value name;                    // the function's name, for backtraces
};

struct Closure : Object {
  Code* code;
  uint32_t nupvals;
  Value upvals[1];  // really nupvals long: captured values, or Boxes for mutated ones
};

struct Ctx;
struct Native;
using NativeFn = Value (*)(Ctx& cx, const Value* args, int nargs);

// What a native reaches beyond the Lisp heap, declared when it is registered. Every native that
// opens, reads, writes or even looks for a file declares FileSystem, and the sandbox refuses
// those in one place before they run (call_native in apply.cpp), so no native repeats the check
// and none can word it differently. tests/sandbox probes the undeclared ones.
enum class NativeAccess : uint8_t { HeapOnly, FileSystem };

struct Native : Object {
  NativeFn fn;
  void* data = nullptr;                // host state for std::function natives
  void (*free_data)(void*) = nullptr;  // runs when the Native is swept
  Value name;
  int16_t min_args = 0;
  int16_t max_args = -1;  // -1: any number
  NativeAccess access = NativeAccess::HeapOnly;
  const char* doc = "";
};

struct Box : Object {
  Value value;
};

struct Condition : Object {
  Value kind;       // its condition-type symbol, e.g. simple-error
  Value message;    // a String
  Value slots;      // plist of (:initarg value ...)
  Value backtrace;  // list of strings, innermost first, captured when signalled
  SourcePos pos;    // where it was signalled, when known
};

struct Stream : Object {
  enum Kind : uint8_t { StdOut, StdErr, StringOut, StringIn };
  Kind kind;
  std::string buffer;  // StringOut accumulates here; StringIn reads from here
  size_t pos = 0;
};

// Objects of higher layers (tasks, fluents, designators, ...) live in the heap through this
// door: a class with a name, a tracer for the Values they hold and a finaliser.
class Marker;
struct ForeignClass {
  const char* name;
  void (*trace)(void* data, Marker& m);
  void (*finalize)(void* data);
};
struct Foreign : Object {
  const ForeignClass* cls;
  void* data;
};

}  // namespace arplan
