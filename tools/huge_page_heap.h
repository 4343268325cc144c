// huge_page_heap.h: backs a process's heap with transparent huge pages (Linux, glibc).
//
// A run of the tool is one process per mesh, so every byte it uses is fresh
// memory, and with 4 KiB pages the kernel handles one page fault per 4 KiB
// touched: about 15 000 faults, 0.08-0.15 s of a 0.55 s run on
// refined_elephant.off (44k vertices) on the virtual machine this was
// measured on, where a fault is expensive. Where the system lets a process
// ask for transparent huge pages (/sys/kernel/mm/transparent_hugepage/enabled
// set to "madvise" or "always"), a 2 MiB page takes one fault instead of 512.
//
// This is for programs, not for the library: it changes how the whole
// process allocates, so a program calls it first thing in main(), once.

#ifndef SKELETONIZE_HUGE_PAGE_HEAP_H
#define SKELETONIZE_HUGE_PAGE_HEAP_H

#include <climits>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

/// Makes glibc's allocator serve blocks of up to 32 MiB from one heap, for
/// all threads, grows that heap once by `reserve` bytes of address space
/// (nothing is touched, so nothing is counted as memory in use) and asks the
/// kernel to back that range with huge pages. Freed memory stays in the heap,
/// to be reused rather than given back and faulted in again. Returns whether
/// the range was marked. Where it was not (a limit on address space, THP
/// disabled in the kernel) the heap keeps small pages, with the allocator
/// settings above; on other systems or C libraries nothing is done.
inline bool back_heap_with_huge_pages(std::size_t reserve = std::size_t(1) << 30)
{
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge_page = std::uintptr_t(2) << 20;
  if(reserve > std::size_t(INT_MAX)) reserve = std::size_t(INT_MAX);
  // One arena: what worker threads allocate comes from the same heap.
  if(mallopt(M_ARENA_MAX, 1) == 0) return false;
  // Blocks below glibc's largest threshold come from the heap, not from
  // mappings of their own, which have small pages and are unmapped on free.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
  // The next growth of the heap adds `reserve` bytes beyond what is asked.
  mallopt(M_TOP_PAD, int(reserve));
  const std::uintptr_t before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* block = std::malloc(std::size_t(1) << 20);
  const std::uintptr_t after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  std::free(block);
  mallopt(M_TOP_PAD, 64 << 20);  // later growth, if any, in steps of 64 MiB
  if(block == nullptr || after < before + reserve / 2) return false;  // the heap did not grow
  const std::uintptr_t begin = (before + huge_page - 1) & ~(huge_page - 1), end = after & ~(huge_page - 1);
  if(end <= begin) return false;
  return madvise(reinterpret_cast<void*>(begin), std::size_t(end - begin), MADV_HUGEPAGE) == 0;
#else
  (void)reserve;
  return false;
#endif
}

#endif // SKELETONIZE_HUGE_PAGE_HEAP_H
