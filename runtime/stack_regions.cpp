#include "runtime/stack_regions.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <new>

#if defined(ARPLAN_ASAN)
#include <sanitizer/asan_interface.h>
#endif

namespace arplan {

StackRegions::~StackRegions() {
  for (const Region& r : spare_) munmap(r.base, r.bytes);
}

void* StackRegions::take(size_t bytes, bool guard) {
  for (size_t i = spare_.size(); i-- > 0;)
    if (spare_[i].bytes == bytes && spare_[i].guard == guard) {
      void* base = spare_[i].base;
      spare_.erase(spare_.begin() + static_cast<long>(i));
      return base;
    }
  void* base = mmap(nullptr, bytes, PROT_READ | PROT_WRITE,
                    MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE | MAP_STACK, -1, 0);
  if (base == MAP_FAILED) throw std::bad_alloc();
  if (guard) mprotect(base, static_cast<size_t>(sysconf(_SC_PAGESIZE)), PROT_NONE);
  return base;
}

void StackRegions::give(void* base, size_t bytes, bool guard) {
  if (spare_.size() >= kMaxSpare) {
    munmap(base, bytes);
    return;
  }
#if defined(ARPLAN_ASAN)
  // Frames of the context that ended may still be poisoned; the next user starts clean.
  const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  char* usable = static_cast<char*>(base) + (guard ? page : 0);
  __asan_unpoison_memory_region(usable, bytes - (guard ? page : 0));
#endif
  spare_.push_back({base, bytes, guard});
}

}  // namespace arplan
