#include "core/heap.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// Sanitizer builds replace malloc: mallopt() and the heap's layout mean nothing there.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define P3DS_FOREIGN_MALLOC 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define P3DS_FOREIGN_MALLOC 1
#endif
#endif

namespace p3ds {

namespace {

constexpr uintptr_t kPage = 4096;

#if defined(__GLIBC__) && !defined(P3DS_FOREIGN_MALLOC)
bool g_huge_heap = false;                        // keepHeapMapped() advised huge pages on the heap
constexpr uintptr_t kHuge = uintptr_t{2} << 20;  // x86-64's transparent huge page
uintptr_t g_advised_end = 0;                     // end of the heap's part advised for huge pages so far
// The part of the heap below its first 2 MB boundary: allocated once and never touched, so that
// every later allocation comes from the huge-page part. Reachable from here, so leak checkers
// do not count it.
void* volatile g_heap_head = nullptr;  // volatile: the store (and so the malloc) must stay
#endif

}  // namespace

void keepHeapMapped() {
#if defined(__GLIBC__) && !defined(P3DS_FOREIGN_MALLOC)
  mallopt(M_MMAP_THRESHOLD, 512 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // The heap grows once, now, by a 64 MB block: address space only, a page is taken when first
  // written. The advice goes on every whole 2 MB extent of the block *before* anything is
  // written there: a small page mapped into an extent first would keep it off huge pages for
  // good (its page table stays). malloc writes the next chunk's header right after the block,
  // which is why the advised range ends below it.
  mallopt(M_TOP_PAD, 1 << 20);
  constexpr size_t kProbe = size_t{64} << 20;
  void* probe = std::malloc(kProbe);
  if (!probe) return;
  const uintptr_t lo = reinterpret_cast<uintptr_t>(probe);
  const uintptr_t top = reinterpret_cast<uintptr_t>(sbrk(0));
  const uintptr_t a = (lo + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t e = (lo + kProbe) & ~(kHuge - 1);
  // Only if the probe came from the brk heap (the break above it) and a whole huge page fits.
  const bool advised =
      top >= lo + kProbe && e > a && madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE) == 0;
  g_huge_heap = advised;
  if (advised) g_advised_end = e;
  std::free(probe);  // back into the top chunk, which starts at the probe again
  // Fill the heap below the first boundary with one block that is never touched (so it costs
  // no memory): the program's allocations then start on huge pages. glibc's chunk header is
  // 16 bytes.
  if (advised && a - lo > 64) g_heap_head = std::malloc(a - lo - 16);
#endif
}

void prefaultHeap(size_t bytes) {
  bytes = std::min(bytes, size_t{1} << 30);
  if (bytes == 0) return;
#if defined(__GLIBC__) && !defined(P3DS_FOREIGN_MALLOC)
  if (g_huge_heap) {
    // On huge pages a first touch costs one fault per 2 MB, and populating part of a 2 MB extent
    // would map it with small pages instead (measured: 1.7–2.6 ms against 0.15 ms for 1 MB). So
    // only extend the advice: the heap grows by the block (address space) and its whole 2 MB
    // extents past the part advised so far are advised before anything is written there.
    void* p = std::malloc(bytes);
    if (!p) return;
    const uintptr_t lo = reinterpret_cast<uintptr_t>(p);
    const uintptr_t a = std::max((lo + kHuge - 1) & ~(kHuge - 1), g_advised_end);
    const uintptr_t e = (lo + bytes) & ~(kHuge - 1);
    if (e > a && reinterpret_cast<uintptr_t>(sbrk(0)) >= lo + bytes &&
        madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE) == 0)
      g_advised_end = e;
    std::free(p);
    return;
  }
#endif
  void* p = std::malloc(bytes);
  if (!p) return;
  const uintptr_t a = (reinterpret_cast<uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
  const uintptr_t e = (reinterpret_cast<uintptr_t>(p) + bytes) & ~(kPage - 1);
  if (e > a) {
    void* start = reinterpret_cast<void*>(a);
#ifdef MADV_POPULATE_WRITE
    if (madvise(start, e - a, MADV_POPULATE_WRITE) != 0)
#endif
      for (uintptr_t q = a; q < e; q += kPage) *reinterpret_cast<volatile char*>(q) = 0;
  }
  std::free(p);
}

}  // namespace p3ds
