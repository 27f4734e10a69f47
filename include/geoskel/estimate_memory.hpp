#pragma once

// Peak memory of extract_skeleton, estimated before anything is allocated, so that a cloud too
// large for the machine is refused (or downsampled) at once instead of running out of memory
// an hour in.

#include <cstddef>
#include <cstdint>

#include "geoskel/params.hpp"

namespace geoskel {

/// An upper estimate of the peak resident memory, in bytes, of reading and skeletonizing
/// `point_count` points with `params`, process baseline included. The neighbour lists dominate:
/// their size grows with n, so an automatic n (neighbor_count 0) is costed at its cap
/// (max_neighbor_count). Calibrated with /usr/bin/time -v on the benchmark tree (binary PLY,
/// 2 threads, the fit score on, the CLI keeping freed memory for reuse): measured peaks of
/// 40 / 75 MiB at 100k points and 354 / 695 MiB at 1M points for n = 10 / 24 are 6 to 40 %
/// below this estimate (68 / 102, 404 / 738 MiB).
/// Never fails.
std::uint64_t estimate_peak_bytes(std::size_t point_count, const Params& params);

}  // namespace geoskel
