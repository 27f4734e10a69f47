// k nearest neighbours of every point with one k-d tree, queried in parallel.

#include <algorithm>

#include "detail/point_kd_tree.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel::detail {

NearestNeighborLists find_nearest_neighbors(const PointCloud& cloud, std::size_t k) {
  NearestNeighborLists lists;
  lists.row_length = k;
  const std::size_t n = cloud.size();
  lists.indices.assign(n * k, 0);
  const PointKdTree tree(cloud.points);
  const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel
  {
    // Self is among the k + 1 nearest (distance 0) unless k + 1 duplicates tie with it.
    std::vector<std::uint32_t> found(k + 1);
    std::vector<float> d2(k + 1);
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < count; ++i) {
      const auto self = static_cast<std::uint32_t>(i);
      const std::size_t got = tree.nearest(cloud.points[self], k + 1, found.data(), d2.data());
      std::uint32_t* row = lists.indices.data() + static_cast<std::size_t>(i) * k;
      std::size_t written = 0;
      for (std::size_t j = 0; j < got && written < k; ++j) {
        if (found[j] != self) row[written++] = found[j];
      }
      // Only reachable when k >= size; the callers never ask for that.
      for (; written < k; ++written) row[written] = self;
    }
  }
  return lists;
}

}  // namespace geoskel::detail
