// The garbage-collected heap: a precise, non-moving mark-sweep collector over size-classed
// blocks. Collection never happens inside an allocation, only at the evaluator's safe points
// (function entry and loop back-edges), so native code may allocate freely between calls back
// into Lisp without rooting its temporaries.
#pragma once

#include <cstddef>
#include <new>
#include <utility>
#include <vector>

#include "runtime/value.hpp"

namespace arplan {

class Marker {
 public:
  void mark(Value v) {
    if (!v.is_object()) return;
    Object* o = v.as_object();
    if (o->marked) return;
    o->marked = 1;
    stack_.push_back(o);
  }
  void mark(const Object* o) {
    if (o) mark(Value::object(o));
  }

 private:
  friend class Heap;
  std::vector<Object*> stack_;
};

class Heap {
 public:
  static constexpr uint8_t kLargeObject = 0xff;

  Heap();
  ~Heap();
  Heap(const Heap&) = delete;
  Heap& operator=(const Heap&) = delete;

  template <class T, class... Args>
  T* make(Type type, Args&&... args) {
    return make_sized<T>(sizeof(T), type, std::forward<Args>(args)...);
  }
  template <class T, class... Args>
  T* make_sized(size_t bytes, Type type, Args&&... args) {
    void* p = allocate(bytes);
    T* obj = new (p) T(std::forward<Args>(args)...);
    obj->type = type;
    obj->marked = 0;
    obj->size_class = last_size_class_;
    return obj;
  }

  // Bytes the collector should count that live outside the heap (string and vector storage).
  void note_external(size_t bytes) { since_gc_ += bytes; }

  bool wants_collection() const { return since_gc_ >= threshold_; }
  // With a cap, allocation between safe points that would take the heap past twice the cap
  // throws std::bad_alloc (natives turn it into a heap-exhausted error): a native building a
  // huge structure cannot wait for the next collection to be stopped.
  void set_cap(size_t bytes) { cap_ = bytes; }
  bool over_cap(size_t extra) const { return cap_ && live_ + since_gc_ + extra > 2 * cap_; }
  size_t live_bytes() const { return live_; }
  size_t allocated_bytes() const { return live_ + since_gc_; }
  size_t collections() const { return collections_; }

  // Marks from whatever add_roots marks, then sweeps. `before_sweep` sees the marks (for weak
  // tables such as the source-position map).
  template <class AddRoots, class BeforeSweep>
  void collect(AddRoots&& add_roots, BeforeSweep&& before_sweep) {
    Marker m;
    add_roots(m);
    drain(m);
    before_sweep();
    sweep();
  }

  // Static helper for tracing one object's children; used by drain().
  static void trace_children(Object* o, Marker& m);

 private:
  void* allocate(size_t bytes);
  void* allocate_large(size_t bytes);
  void* allocate_from_new_block(int size_class);
  void sync_bump_limits();
  void drain(Marker& m);
  void sweep();
  static void destroy(Object* o);

  struct FreeSlot {
    Object header;
    FreeSlot* next;
  };
  // Slots are handed out by bumping through the newest block of each class, so memory is only
  // touched as it is used; `initialized` is how far that has got.
  struct Block {
    char* memory;
    int size_class;
    size_t initialized;
  };
  static constexpr int kNumClasses = 16;  // 16, 32, ..., 256 bytes
  static constexpr size_t kBlockBytes = 256 * 1024;

  FreeSlot* free_[kNumClasses] = {};
  char* bump_[kNumClasses] = {};
  char* bump_end_[kNumClasses] = {};
  size_t bump_block_[kNumClasses] = {};  // index in blocks_ of the block being bumped through
  std::vector<Block> blocks_;
  std::vector<char*> spare_blocks_;  // emptied blocks kept for reuse (up to kSpareBlocks)
  static constexpr size_t kSpareBlocks = 32;
  std::vector<std::pair<Object*, size_t>> large_;
  uint8_t last_size_class_ = 0;
  size_t since_gc_ = 0;
  size_t live_ = 0;
  size_t threshold_ = 8u << 20;
  size_t collections_ = 0;
  size_t cap_ = 0;
};

}  // namespace arplan
