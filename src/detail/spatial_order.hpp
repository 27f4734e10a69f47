#pragma once

// A cache-friendly order of the points: sorted along a Morton (Z-order) curve, so that points
// near in space are near in memory and every stage's neighbour accesses stay in cache.

#include <cstdint>
#include <span>
#include <vector>

#include "detail/bounding_box.hpp"
#include "geoskel/point_cloud.hpp"

namespace geoskel::detail {

/// Bits per axis of a Morton code: 3 * 21 = 63 bits, one cube of 2^21 cells a side.
inline constexpr int kMortonBits = 21;

/// The Morton code of every point, over the bounding cube of all of them.
std::vector<std::uint64_t> morton_codes(std::span<const Vec3> points);

/// The same for a caller that has the points' bounding box already.
std::vector<std::uint64_t> morton_codes(std::span<const Vec3> points, const Bounds& box);

/// The indices sorted by code; ties (equal codes) keep index order, so the result is
/// deterministic.
std::vector<std::uint32_t> order_by_code(const std::vector<std::uint64_t>& codes);

/// order[k] is the input index of the k-th point along the curve (order_by_code of
/// morton_codes).
std::vector<std::uint32_t> spatial_order(const PointCloud& cloud);

}  // namespace geoskel::detail
