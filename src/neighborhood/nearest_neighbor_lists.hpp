#pragma once

// The k nearest neighbours of every point, self excluded, as one flat array: the first n
// entries of each row are the n nearest, so graphs of every order n <= k come from one query.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "geoskel/default_init_allocator.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/point_cloud.hpp"

namespace geoskel::detail {

struct MortonOctree;

struct NearestNeighborLists {
  std::size_t row_length = 0;  ///< k
  /// size points * k, row i = neighbours of point i; not zeroed before the search writes every
  /// row, from all threads (without the serial zero fill the kNN graph at 2 threads took 0.94
  /// instead of 0.99 s at 1M points and 10.8 instead of 11.6 s at 10M, same-session medians).
  DefaultInitVector<std::uint32_t> indices;
  /// The index the lists were found with, for later queries on the same cloud (empty for
  /// lists of a subset).
  std::shared_ptr<const MortonOctree> index;
};

/// The unit vector from point i towards its nearest neighbour in `lists` (row length at least
/// 1); zero where that neighbour is a duplicate of it.
inline Vec3 direction_to_nearest(const PointCloud& cloud, const NearestNeighborLists& lists,
                                 std::size_t i) {
  const Vec3 d = cloud.points[lists.indices[i * lists.row_length]] - cloud.points[i];
  const double length = norm(d);
  return length > 0.0 ? d * (1.0 / length) : Vec3{0, 0, 0};
}

/// The k nearest others of every point, nearest first, ties in distance to the smaller
/// index; rows padded with the point itself only when k >= size.
NearestNeighborLists find_nearest_neighbors(const PointCloud& cloud, std::size_t k);

/// The same for the points `queries` of the tree's cloud only: row r is queries[r]'s.
NearestNeighborLists find_nearest_neighbors_of(const MortonOctree& tree,
                                               std::span<const std::uint32_t> queries,
                                               std::size_t k);

/// How many neighbours build_neighborhood_graph asks for first, so that a caller who needs
/// nearest neighbours anyway (the outlier test) can ask once for both.
std::size_t first_query_size(std::size_t count, int neighbor_count, int min_neighbor_count,
                             int max_neighbor_count);

/// build_neighborhood_graph on lists already found (of any row length; it asks for more when
/// the joins of the automatic n need them). With the automatic n, the graph's components are
/// moved into *components (when given); with a given n it is left as it was.
NeighborhoodGraph build_neighborhood_graph_from(const PointCloud& cloud, NearestNeighborLists lists,
                                                int neighbor_count, int min_neighbor_count,
                                                int max_neighbor_count, double max_edge_ratio,
                                                bool bridge_contours,
                                                GraphComponents* components = nullptr,
                                                int twig_neighbor_count = 0);

}  // namespace geoskel::detail
