#include "reuse_freed_memory.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>  // defines __GLIBC__ where glibc is the C library

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace geoskel::cli {
namespace {

constexpr std::size_t kKeptFreeBytes = std::size_t{1} << 30;

#if defined(__GLIBC__)
// The size of a transparent huge page on x86-64 and arm64 with 4 KiB pages.
constexpr std::uintptr_t kHugePageBytes = std::uintptr_t{2} << 20;

/// Asks the kernel to back the whole huge pages inside the block with huge pages: one fault
/// then maps 2 MiB instead of 4 KiB. On this VM (kernel 6.18, THP in madvise mode) a GiB of
/// reused memory faulted in from two threads in 1.8 s in small pages and 0.05 s in huge ones;
/// fresh memory still has to be cleared, so the CLI at 1M points took 22,000 faults instead
/// of 80,000 and about 4 % less time (measured). With THP set to never the advice does
/// nothing, and on a kernel without THP it fails: the pages stay small, nothing else changes.
void advise_huge_pages(volatile char* block, std::size_t bytes) {
#if defined(MADV_HUGEPAGE)
  const auto first = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t begin = (first + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
  const std::uintptr_t end = (first + bytes) & ~(kHugePageBytes - 1);
  // NOLINTNEXTLINE(performance-no-int-to-ptr): the address came from the block itself
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)block;
  (void)bytes;
#endif
}
#endif

// What an earlier call faulted in and left in the heap (kept, as the heap is no longer
// trimmed): a later call for as much or less has nothing to do.
std::size_t prefaulted_bytes = 0;

}  // namespace

void reuse_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);  // large blocks come from the heap too
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(kKeptFreeBytes));  // and stay mapped when freed
#endif
}

void prefault_heap(std::size_t bytes, int threads) {
#if defined(__GLIBC__)
  if (bytes < kPrefaultMinimumBytes || bytes <= prefaulted_bytes) return;
  // Kept when freed: no trimming at all (-1), as the threshold is an int and ten million points
  // prefault more than 2 GiB (a block capped there left a third of the peak to fault in from
  // one thread).
  mallopt(M_TRIM_THRESHOLD, -1);
  auto* block = static_cast<volatile char*>(std::malloc(bytes));
  if (block == nullptr) return;
  advise_huge_pages(block, bytes);
  const auto page = static_cast<std::size_t>(std::max(4096L, sysconf(_SC_PAGESIZE)));
  const auto pages = static_cast<std::int64_t>(bytes / page);
  const int team = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(team)
  for (std::int64_t i = 0; i < pages; ++i) block[static_cast<std::size_t>(i) * page] = 0;
  std::free(const_cast<char*>(block));
  prefaulted_bytes = bytes;
#else
  (void)bytes;
  (void)threads;
#endif
}

}  // namespace geoskel::cli
