#pragma once

namespace geoskel::cli {

/// Asks the C library to keep freed memory for the next allocation instead of handing it back
/// to the kernel. glibc maps every block above its mmap threshold (at most 32 MiB) on its own
/// and unmaps it on free, so each stage's point-sized arrays (tens of megabytes at a million
/// points) would pay the page faults of fresh memory again: a sixth of the run's time at 1M
/// points on a virtual machine, where faults are dear. Peak memory stays the same, since the
/// stages free before they allocate. Process-wide, so only the CLI does it, never the library.
void reuse_freed_memory();

}  // namespace geoskel::cli
