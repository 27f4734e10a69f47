#pragma once

// Runs of a skeleton between branch nodes, walked from a branch node down one child or up to
// the previous branch node, and their median radius: what branch placement and spur pruning
// measure a branch by.

#include <cstddef>
#include <limits>
#include <vector>

#include "geoskel/skeleton.hpp"
#include "refine/skeleton_children.hpp"

namespace geoskel::detail {

/// Nodes below `branch` along its child `first`, up to `max_length` of curve or to the next
/// branch node or tip (included).
std::vector<std::size_t> child_run(const Skeleton& skeleton, const SkeletonChildren& kids,
                                   std::size_t branch, std::size_t first,
                                   double max_length = std::numeric_limits<double>::infinity());

/// Ancestors of `branch` up to the previous branch node or root (included; `branch` is not),
/// nearest first, with their curve distance from it.
void parent_run(const Skeleton& skeleton, const SkeletonChildren& kids, std::size_t branch,
                std::vector<std::size_t>& nodes, std::vector<double>& arc);

/// The upper median of the nodes' radii; `nodes` must not be empty.
double median_radius(const Skeleton& skeleton, const std::vector<std::size_t>& nodes);

}  // namespace geoskel::detail
