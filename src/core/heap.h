#pragma once
// Page faults are expensive in a VM (measured here: ~10 µs each through the guest's fault path),
// and a fresh process touches every page of its big buffers once. These helpers let a program
// that knows roughly how much heap it will use take those pages in one system call.
#include <cstddef>

namespace p3ds {

// glibc: keep big allocations on the heap (no mmap per vector, no trimming), so that pages once
// touched are reused by the next buffer instead of being unmapped and faulted again. Call once,
// early in main(). No effect on other C libraries.
void keepHeapMapped();

// Grows the heap by `bytes`, asks for transparent huge pages on it (where THP is enabled),
// populates it in one call (MADV_POPULATE_WRITE, Linux ≥ 5.14; else by touching each page) and
// gives it back to malloc, which then hands the same pages to the program's buffers. Use after
// keepHeapMapped(). At most 1 GiB; 0 does nothing.
void prefaultHeap(size_t bytes);

}  // namespace p3ds
