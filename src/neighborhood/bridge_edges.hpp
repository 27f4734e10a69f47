#pragma once

// Extra graph edges for points whose nearest neighbours all lie along one line: the sampling is
// anisotropic there (contours of a planar scan, scan lines of a LiDAR sweep), and the n nearest
// points never reach the next contour however large n grows within reason.

#include <cstdint>
#include <utility>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel::detail {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

/// Whether the n nearest neighbours of a point (offsets from it) lie within 20 degrees of the
/// line through its nearest neighbour: a point on a contour, not on a sampled patch.
bool neighbors_lie_along_a_line(const Vec3& point, const PointCloud& cloud,
                                const std::uint32_t* neighbors, std::size_t n);

/// For every point whose n nearest neighbours lie along a line, an edge to the nearest point
/// across that line on each side (offset more than 45 degrees from the line, on opposite sides
/// of it), among its kBridgePool nearest, or its kWideBridgePool nearest when the first search
/// does not find both sides, or within twice the first side's length when that does not
/// either: the neighbours on the next contours. Where a tube ends, the
/// search beyond its last contour lands on another branch; such a bridge would carry the
/// geodesic across the gap, so it is left out when it is over twice as long as the near
/// side's, or when its far end sees a contour nearer than half its length on the near side
/// that is not the start's own. Sorted pairs (i < j), sorted and without repeats, so the
/// graph does not depend on the thread count.
std::vector<Edge> find_bridge_edges(const PointCloud& cloud, const NearestNeighborLists& lists,
                                    std::size_t n);

/// How many nearest points a contour point searches for its bridges: enough to see past 40
/// points of its own contour, so contours may be 20x denser along than across.
constexpr std::size_t kBridgePool = 48;
constexpr std::size_t kWideBridgePool = 192;

}  // namespace geoskel::detail
