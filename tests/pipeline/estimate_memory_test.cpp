// The peak-memory estimate: linear in the points, growing with n, an automatic n costed at its
// cap, and above what the pipeline was measured to use.

#include <gtest/gtest.h>

#include "geoskel/estimate_memory.hpp"

namespace geoskel {
namespace {

TEST(EstimateMemory, AutomaticNIsCostedAtItsCap) {
  Params automatic;
  Params capped;
  capped.neighbor_count = automatic.max_neighbor_count;
  EXPECT_EQ(estimate_peak_bytes(1000000, automatic), estimate_peak_bytes(1000000, capped));
  Params small;
  small.neighbor_count = 10;
  EXPECT_LT(estimate_peak_bytes(1000000, small), estimate_peak_bytes(1000000, automatic));
}

TEST(EstimateMemory, GrowsLinearlyWithThePoints) {
  const Params params;
  const std::uint64_t base = estimate_peak_bytes(0, params);
  const std::uint64_t million = estimate_peak_bytes(1000000, params) - base;
  EXPECT_EQ(estimate_peak_bytes(10000000, params) - base, 10 * million);
}

TEST(EstimateMemory, AboveTheMeasuredPeaks) {
  // Peak RSS of `geoskel extract` on the benchmark tree, 2 threads (estimate_memory.hpp).
  Params n10;
  n10.neighbor_count = 10;
  Params n24;
  n24.neighbor_count = 24;
  EXPECT_GT(estimate_peak_bytes(100000, n10), 40u << 20);
  EXPECT_GT(estimate_peak_bytes(100000, n24), 75u << 20);
  EXPECT_GT(estimate_peak_bytes(1000000, n10), 354u << 20);
  EXPECT_GT(estimate_peak_bytes(1000000, n24), 695u << 20);
  // ... and not wildly above: within 1.2x at 1M points.
  EXPECT_LT(estimate_peak_bytes(1000000, n24), 1.2 * (695u << 20));
}

}  // namespace
}  // namespace geoskel
