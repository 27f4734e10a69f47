#pragma once

// The k nearest neighbours of every point, self excluded, as one flat array: the first n
// entries of each row are the n nearest, so graphs of every order n <= k come from one query.

#include <cstdint>
#include <vector>

#include "geoskel/point_cloud.hpp"

namespace geoskel::detail {

struct NearestNeighborLists {
  std::size_t row_length = 0;          ///< k
  std::vector<std::uint32_t> indices;  ///< size points * k, row i = neighbours of point i
};

NearestNeighborLists find_nearest_neighbors(const PointCloud& cloud, std::size_t k);

}  // namespace geoskel::detail
