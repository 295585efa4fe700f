// Mark-sweep over size-classed blocks. Small objects (≤ 256 bytes) come from per-class free
// lists threaded through 256 KiB blocks; larger ones are allocated one by one. Marking uses an
// explicit stack, so deep lists never recurse on the C stack.
#include "runtime/heap.hpp"

#include <algorithm>
#include <cstdlib>

namespace arplan {

void destroy_code_body(CodeBody* body);  // eval side; frees a lambda's node tree

Heap::Heap() = default;

Heap::~Heap() {
  sync_bump_limits();
  for (Block& b : blocks_) {
    size_t slot = static_cast<size_t>(b.size_class + 1) * 16;
    for (size_t off = 0; off + slot <= b.initialized; off += slot) {
      auto* o = reinterpret_cast<Object*>(b.memory + off);
      if (o->type != Type::Free) destroy(o);
    }
    std::free(b.memory);
  }
  for (auto [o, bytes] : large_) {
    destroy(o);
    std::free(o);
  }
  for (char* b : spare_blocks_) std::free(b);
}

void* Heap::allocate(size_t bytes) {
  if (bytes > 256) return allocate_large(bytes);
  int cls = static_cast<int>((bytes + 15) / 16) - 1;
  size_t slot = static_cast<size_t>(cls + 1) * 16;
  since_gc_ += slot;
  last_size_class_ = static_cast<uint8_t>(cls);
  if (FreeSlot* s = free_[cls]) {
    free_[cls] = s->next;
    return s;
  }
  if (bump_[cls] && bump_[cls] + slot <= bump_end_[cls]) {
    void* p = bump_[cls];
    bump_[cls] += slot;
    return p;
  }
  return allocate_from_new_block(cls);
}

void* Heap::allocate_large(size_t bytes) {
  if (over_cap(bytes)) throw std::bad_alloc();
  void* p = std::malloc(bytes);
  if (!p) throw std::bad_alloc();
  large_.push_back({static_cast<Object*>(p), bytes});
  since_gc_ += bytes;
  last_size_class_ = kLargeObject;
  return p;
}

void* Heap::allocate_from_new_block(int cls) {
  if (over_cap(kBlockBytes)) throw std::bad_alloc();
  sync_bump_limits();
  char* mem;
  if (!spare_blocks_.empty()) {
    mem = spare_blocks_.back();
    spare_blocks_.pop_back();
  } else {
    mem = static_cast<char*>(std::malloc(kBlockBytes));
    if (!mem) throw std::bad_alloc();
  }
  size_t slot = static_cast<size_t>(cls + 1) * 16;
  blocks_.push_back({mem, cls, 0});
  bump_block_[cls] = blocks_.size() - 1;
  bump_[cls] = mem + slot;
  bump_end_[cls] = mem + (kBlockBytes / slot) * slot;
  return mem;
}

// Records in each bump block how far its slots have been handed out.
void Heap::sync_bump_limits() {
  for (int cls = 0; cls < kNumClasses; ++cls)
    if (bump_[cls])
      blocks_[bump_block_[cls]].initialized =
          static_cast<size_t>(bump_[cls] - blocks_[bump_block_[cls]].memory);
}

void Heap::trace_children(Object* o, Marker& m) {
  switch (o->type) {
    case Type::Cons: {
      auto* c = static_cast<Cons*>(o);
      m.mark(c->car);
      m.mark(c->cdr);
      break;
    }
    case Type::Symbol: {
      auto* s = static_cast<Symbol*>(o);
      m.mark(s->value);
      m.mark(s->macro);
      m.mark(s->plist);
      break;
    }
    case Type::Vector:
      for (Value v : static_cast<Vector*>(o)->items) m.mark(v);
      break;
    case Type::HashTable:
      for (auto& [k, v] : static_cast<HashTable*>(o)->entries) {
        m.mark(k);
        m.mark(v);
      }
      break;
    case Type::Code: {
      auto* c = static_cast<Code*>(o);
      for (Value v : c->constants) m.mark(v);
      m.mark(c->name);
      break;
    }
    case Type::Closure: {
      auto* c = static_cast<Closure*>(o);
      m.mark(c->code);
      for (uint32_t i = 0; i < c->nupvals; ++i) m.mark(c->upvals[i]);
      break;
    }
    case Type::Native:
      m.mark(static_cast<Native*>(o)->name);
      break;
    case Type::Box:
      m.mark(static_cast<Box*>(o)->value);
      break;
    case Type::Condition: {
      auto* c = static_cast<Condition*>(o);
      m.mark(c->kind);
      m.mark(c->message);
      m.mark(c->slots);
      m.mark(c->backtrace);
      break;
    }
    case Type::Foreign: {
      auto* f = static_cast<Foreign*>(o);
      if (f->cls->trace) f->cls->trace(f->data, m);
      break;
    }
    case Type::Free:
    case Type::String:
    case Type::Float:
    case Type::Stream:
      break;
  }
}

void Heap::drain(Marker& m) {
  while (!m.stack_.empty()) {
    Object* o = m.stack_.back();
    m.stack_.pop_back();
    trace_children(o, m);
  }
}

void Heap::destroy(Object* o) {
  switch (o->type) {
    case Type::Symbol:
      static_cast<Symbol*>(o)->~Symbol();
      break;
    case Type::String:
      static_cast<String*>(o)->~String();
      break;
    case Type::Vector:
      static_cast<Vector*>(o)->~Vector();
      break;
    case Type::HashTable:
      static_cast<HashTable*>(o)->~HashTable();
      break;
    case Type::Code: {
      auto* c = static_cast<Code*>(o);
      destroy_code_body(c->body);
      c->~Code();
      break;
    }
    case Type::Native: {
      auto* n = static_cast<Native*>(o);
      if (n->free_data) n->free_data(n->data);
      break;
    }
    case Type::Stream:
      static_cast<Stream*>(o)->~Stream();
      break;
    case Type::Foreign: {
      auto* f = static_cast<Foreign*>(o);
      if (f->cls->finalize) f->cls->finalize(f->data);
      break;
    }
    default:
      break;
  }
  o->type = Type::Free;
}

// Empty blocks go back to the C allocator, so a burst of garbage does not pin memory; a few
// are kept, since a program that churns would otherwise fault the same pages in again.
void Heap::sweep() {
  sync_bump_limits();
  size_t live = 0;
  for (auto& head : free_) head = nullptr;
  size_t kept_blocks = 0;
  char* bump_memory[kNumClasses];
  for (int cls = 0; cls < kNumClasses; ++cls) {
    bump_memory[cls] = bump_[cls] ? blocks_[bump_block_[cls]].memory : nullptr;
  }
  for (Block& b : blocks_) {
    size_t slot = static_cast<size_t>(b.size_class + 1) * 16;
    FreeSlot* block_head = free_[b.size_class];
    size_t block_live = 0;
    for (size_t off = b.initialized; off >= slot;) {
      off -= slot;
      auto* o = reinterpret_cast<Object*>(b.memory + off);
      if (o->type != Type::Free && o->marked) {
        o->marked = 0;
        ++block_live;
      } else {
        if (o->type != Type::Free) destroy(o);
        auto* s = reinterpret_cast<FreeSlot*>(o);
        s->header.type = Type::Free;
        s->next = block_head;
        block_head = s;
      }
    }
    bool bumping = b.memory == bump_memory[b.size_class];
    if (block_live == 0) {
      if (bumping) bump_[b.size_class] = bump_end_[b.size_class] = nullptr;
      if (spare_blocks_.size() < kSpareBlocks)
        spare_blocks_.push_back(b.memory);
      else
        std::free(b.memory);
      continue;
    }
    free_[b.size_class] = block_head;
    live += block_live * slot;
    if (bumping) bump_block_[b.size_class] = kept_blocks;
    blocks_[kept_blocks++] = b;
  }
  blocks_.resize(kept_blocks);
  size_t kept = 0;
  for (auto [o, bytes] : large_) {
    if (o->marked) {
      o->marked = 0;
      large_[kept++] = {o, bytes};
      live += bytes;
    } else {
      destroy(o);
      std::free(o);
    }
  }
  large_.resize(kept);
  live_ = live;
  since_gc_ = 0;
  threshold_ = std::max<size_t>(8u << 20, live_);
  ++collections_;
}

}  // namespace arplan
