#include "runtime/stack_regions.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <memory>
#include <new>
#include <vector>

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
  unpoison_used(base, bytes, guard);
  if (spare_.size() >= kMaxSpare) {
    munmap(base, bytes);
    return;
  }
  spare_.push_back({base, bytes, guard});
}

#if defined(ARPLAN_ASAN)
// Frames of the context that ended may still be poisoned; the next user of the addresses (this
// region again, or a mapping made after it is unmapped) must start clean. Only pages the
// context touched can hold poison, so only the shadow of resident pages is cleared: clearing
// all of a 4 GiB main stack wrote 512 MiB of shadow per runtime.
void StackRegions::unpoison_used(void* base, size_t bytes, bool guard) {
  const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  char* usable = static_cast<char*>(base) + (guard ? page : 0);
  const size_t pages = (bytes - (guard ? page : 0)) / page;
  // Filled by mincore: 1 for a resident page, 0 for one never touched (the other bits are
  // reserved and zero). memchr scans the 1 MiB of a 4 GiB stack without coverage callbacks.
  std::unique_ptr<unsigned char[]> resident(new unsigned char[pages]);
  if (mincore(usable, pages * page, resident.get()) != 0) {
    __asan_unpoison_memory_region(usable, pages * page);
    return;
  }
  const unsigned char* begin = resident.get();
  const unsigned char* end = begin + pages;
  for (const unsigned char* p = begin; p < end;) {
    const auto* run = static_cast<const unsigned char*>(std::memchr(p, 1, end - p));
    if (!run) break;
    const auto* after = static_cast<const unsigned char*>(std::memchr(run, 0, end - run));
    if (!after) after = end;
    __asan_unpoison_memory_region(usable + (run - begin) * page, (after - run) * page);
    p = after;
  }
}
#else
void StackRegions::unpoison_used(void*, size_t, bool) {}
#endif

}  // namespace arplan
