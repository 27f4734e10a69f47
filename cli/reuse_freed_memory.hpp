#pragma once

#include <cstddef>

namespace geoskel::cli {

/// Asks the C library to keep freed memory for the next allocation instead of handing it back
/// to the kernel. glibc maps every block above its mmap threshold (at most 32 MiB) on its own
/// and unmaps it on free, so each stage's point-sized arrays (tens of megabytes at a million
/// points) would pay the page faults of fresh memory again (system time 1.1 s of a 6 s run at 1M
/// points on this VM, where faults are dear; 0.6 s with reuse). The price is fragmentation: peak
/// memory at 1M points grew from 316 to 348 MB (measured), still well under the 400 bytes a
/// point the CLI aims for. Process-wide, so only the CLI does it, never the library.
void reuse_freed_memory();

/// Below this, prefault_heap does nothing: a small run pays few faults.
inline constexpr std::size_t kPrefaultMinimumBytes = std::size_t{64} << 20;

/// Maps `bytes` of heap from `threads` threads at once (0: all) and frees them again, kept for
/// reuse (after reuse_freed_memory). On this VM the first touch of a page is dear (3 s per GB
/// from one thread, 1.5 s from two, measured), and the pipeline's large arrays are mostly
/// first written by one thread (a vector's zero fill): faulting the heap in parallel first
/// halves that cost; the block is advised into transparent huge pages where the kernel has
/// them. Give it less than the run will use, or the peak memory grows. From the first call on
/// the heap is never trimmed (a block of ten million points' 2.4 GB is beyond the int that
/// sets a trim threshold), so a batch run keeps the largest file's peak until it ends. A call
/// for no more than an earlier one does nothing.
void prefault_heap(std::size_t bytes, int threads);

}  // namespace geoskel::cli
