#pragma once

// The outlier test on nearest-neighbour lists already found, so that the pipeline finds the
// nearest neighbours once for the test and the neighborhood graph.

#include <vector>

#include "geoskel/outliers.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel::detail {

/// `lists` must hold at least options.neighbor_count neighbours per point (or size - 1).
std::vector<bool> find_outliers_in_lists(const PointCloud& cloud, const NearestNeighborLists& lists,
                                         const OutlierOptions& options);

/// The k of the test for a cloud of `count` points.
std::size_t outlier_test_size(std::size_t count, const OutlierOptions& options);

}  // namespace geoskel::detail
