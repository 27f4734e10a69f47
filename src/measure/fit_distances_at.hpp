#pragma once

// fit_distances for some of a cloud's points, without copying them out: the sampled fit scores
// a quarter of a million of a large cloud's points, and copying them (with their near nodes)
// into a cloud of their own took a fifth of the fit's time at 1M points.

#include <cstdint>
#include <span>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

/// Writes fit_distances of the points cloud.points[indices[k]] into out[indices[k]] (out has
/// one entry per point of the cloud); the other entries are left as they are. near_node as for
/// fit_distances: one per point of the cloud, or empty.
void fit_distances_at(const PointCloud& cloud, const Skeleton& skeleton,
                      std::span<const std::int32_t> near_node, std::span<const std::size_t> indices,
                      std::vector<double>& out);

}  // namespace geoskel::detail
