#include "core/heap.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace p3ds {

void keepHeapMapped() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 512 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

void prefaultHeap(size_t bytes) {
  bytes = std::min(bytes, size_t{1} << 30);
  if (bytes == 0) return;
  void* p = std::malloc(bytes);
  if (!p) return;
  const uintptr_t page = 4096;
  const uintptr_t a = (reinterpret_cast<uintptr_t>(p) + page - 1) & ~(page - 1);
  const uintptr_t e = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(page - 1);
  if (e > a) {
    void* start = reinterpret_cast<void*>(a);
#ifdef MADV_HUGEPAGE
    madvise(start, e - a, MADV_HUGEPAGE);
#endif
#ifdef MADV_POPULATE_WRITE
    if (madvise(start, e - a, MADV_POPULATE_WRITE) != 0)
#endif
      for (uintptr_t q = a; q < e; q += page) *reinterpret_cast<volatile char*>(q) = 0;
  }
  std::free(p);
}

}  // namespace p3ds
