// Stack memory for contexts and fibers, reserved with MAP_NORESERVE so that only touched pages
// cost memory, and kept for reuse when a context ends: a short task would otherwise spend more
// time in mmap, munmap and their TLB shootdowns than in its own code.
#pragma once

#include <cstddef>
#include <vector>

namespace arplan {

class StackRegions {
 public:
  StackRegions() = default;
  ~StackRegions();
  StackRegions(const StackRegions&) = delete;
  StackRegions& operator=(const StackRegions&) = delete;

  // A region of `bytes` (a multiple of the page size); with `guard`, its lowest page is
  // PROT_NONE. Throws std::bad_alloc when the address space is exhausted.
  void* take(size_t bytes, bool guard);
  // Hands a region back: kept for the next take of the same shape, or unmapped when enough
  // are kept already.
  void give(void* base, size_t bytes, bool guard);

 private:
  struct Region {
    void* base;
    size_t bytes;
    bool guard;
  };
  // Under ASan, clears the shadow of the pages a context used.
  static void unpoison_used(void* base, size_t bytes, bool guard);
  static constexpr size_t kMaxSpare = 16;
  std::vector<Region> spare_;
};

}  // namespace arplan
