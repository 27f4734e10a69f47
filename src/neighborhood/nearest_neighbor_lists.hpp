#pragma once

// The k nearest neighbours of every point, self excluded, as one flat array: the first n
// entries of each row are the n nearest, so graphs of every order n <= k come from one query.

#include <cstdint>
#include <vector>

#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/point_cloud.hpp"

namespace geoskel::detail {

struct NearestNeighborLists {
  std::size_t row_length = 0;          ///< k
  std::vector<std::uint32_t> indices;  ///< size points * k, row i = neighbours of point i
};

NearestNeighborLists find_nearest_neighbors(const PointCloud& cloud, std::size_t k);

/// How many neighbours build_neighborhood_graph asks for first, so that a caller who needs
/// nearest neighbours anyway (the outlier test) can ask once for both.
std::size_t first_query_size(std::size_t count, int neighbor_count, int min_neighbor_count,
                             int max_neighbor_count);

/// build_neighborhood_graph on lists already found (of any row length; it asks for more when
/// the choice of n needs them).
NeighborhoodGraph build_neighborhood_graph_from(const PointCloud& cloud, NearestNeighborLists lists,
                                                int neighbor_count, int min_neighbor_count,
                                                int max_neighbor_count, double max_edge_ratio,
                                                bool bridge_contours);

}  // namespace geoskel::detail
