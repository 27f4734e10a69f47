#pragma once

// Smoothing of the skeletal curves: the paper fits the connected centroids by least squares;
// geoskel fits each branch with a penalised cubic spline and resamples it.

#include <cstdint>
#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Replaces every branch (see split_into_branches) by a smoothing spline through its nodes,
/// resampled at `spacing` (cloud units, > 0) along its length. The tree topology is kept: the
/// ends of every branch (roots, branch nodes, tips) keep their positions, so branches still meet
/// where they met, and the numbers of branches, branch nodes and tips do not change.
///
/// Each coordinate and the radius are fitted by a P-spline (cubic B-splines on knots spaced
/// about two radii of the branch apart, with a second-difference penalty): centroids scatter
/// by a fraction of the radius from level to level, while a tube does not bend much within its
/// own diameter, so that spacing removes the scatter and keeps the bends. A branch of fewer
/// than four nodes is resampled along its polyline.
///
/// Returns, per old node, the new node nearest to it along its branch (for point labels).
/// Throws Error(kBadParams) unless spacing is positive and finite.
std::vector<std::int32_t> smooth_skeleton(Skeleton& skeleton, double spacing);

}  // namespace geoskel
