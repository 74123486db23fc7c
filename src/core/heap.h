#pragma once
// A fresh page costs a great deal in a VM: measured on the project's 2-core VM, writing 1 MB of
// freshly allocated memory takes ~3–4 ms with 4 KB pages (a fault per page through guest and
// host) and ~0.15 ms with 2 MB transparent huge pages. A short-lived program (a swatch, one
// conversion) touches a few MB, so this decides a good part of its run time.
#include <cstddef>

namespace p3ds {

// glibc, call once, early in main():
// - big allocations stay on the heap (no mmap per vector, no trimming), so pages once touched
//   are reused by the next buffer instead of being unmapped and faulted again;
// - the heap grows once by 64 MB of address space, advised for transparent huge pages
//   (MADV_HUGEPAGE; THP in "madvise" or "always" mode), and the program's allocations start at
//   its first 2 MB boundary (the part below it is set aside untouched), so the memory they
//   touch comes in huge pages where the kernel has them.
// Address space is not memory: only touched pages count, here 2 MB at a time. Where THP is
// off ("never"), the advice does nothing and pages come 4 KB at a time (the setting is not read:
// opening the sysfs file costs ~0.15 ms here, more than the check would save). No effect with
// other C libraries or under sanitizers (which replace malloc).
void keepHeapMapped();

// Makes the next `bytes` of heap cheap to touch, for a program about to fill that much. After
// keepHeapMapped() set up huge pages: extends the huge-page advice to cover them (the heap grows
// by that much address space, advised before anything is written there). Otherwise: takes their
// pages in one system call (MADV_POPULATE_WRITE, Linux ≥ 5.14; else by touching each page). Then
// gives them back to malloc, which hands them to the program's buffers. At most 1 GiB; 0 does
// nothing.
void prefaultHeap(size_t bytes);

}  // namespace p3ds
