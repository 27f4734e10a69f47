#pragma once

// A cache-friendly order of the points: sorted along a Morton (Z-order) curve, so that points
// near in space are near in memory and every stage's neighbour accesses stay in cache.

#include <cstdint>
#include <vector>

#include "geoskel/point_cloud.hpp"

namespace geoskel::detail {

/// order[k] is the input index of the k-th point along the curve; ties (equal codes) keep the
/// input order, so the result is deterministic.
std::vector<std::uint32_t> spatial_order(const PointCloud& cloud);

}  // namespace geoskel::detail
