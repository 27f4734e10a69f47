#pragma once

// How much of a cloud is sampled as lines of points rather than as surfaces: the twigs of a
// tree scan (terrestrial LiDAR, simulated scans) are often a point or two across, so a point's
// nearest neighbours run along its twig. The automatic n of such a cloud is then chosen smaller
// (Params::twig_neighbor_count): ten neighbours reach across to the next twig.

#include <cstddef>

#include "geoskel/point_cloud.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel::detail {

/// The share of the points whose `order` nearest neighbours (the first `order` of each row of
/// `lists`, order >= 2 and at most its row length) spread along one line with them: the
/// variance across the widest direction under a tenth of the variance along it. Counted in
/// parallel, the same whatever the threads.
double share_along_lines(const PointCloud& cloud, const NearestNeighborLists& lists,
                         std::size_t order);

}  // namespace geoskel::detail
