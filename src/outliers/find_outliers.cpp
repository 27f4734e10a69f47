// Outliers by local spacing: the distance to the k-th nearest neighbour against the same
// distance at those neighbours and over the whole cloud.

#include "geoskel/outliers.hpp"

#include <algorithm>
#include <cmath>

#include "detail/median.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel {

std::vector<bool> find_outliers(const PointCloud& cloud, const OutlierOptions& options) {
  const std::size_t count = cloud.size();
  std::vector<bool> outlier(count, false);
  if (options.local_ratio <= 0.0 || count < 3) return outlier;
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::max(1, options.neighbor_count)), count - 1);
  const detail::NearestNeighborLists lists = detail::find_nearest_neighbors(cloud, k);
  std::vector<double> spacing(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    spacing[i] = distance(cloud.points[i], cloud.points[lists.indices[i * k + k - 1]]);
  }
  std::vector<double> all = spacing;
  const double global = detail::median_in_place(all);
  std::vector<char> flag(count, 0);
#pragma omp parallel
  {
    std::vector<double> around(k);
#pragma omp for schedule(static)
    for (std::int64_t s = 0; s < signed_count; ++s) {
      const auto i = static_cast<std::size_t>(s);
      for (std::size_t r = 0; r < k; ++r) around[r] = spacing[lists.indices[i * k + r]];
      const double local = detail::median_in_place(around);
      const bool sparse_beside_dense = spacing[i] > options.local_ratio * local;
      const bool far_from_all = spacing[i] > options.global_ratio * global;
      flag[i] = (sparse_beside_dense || far_from_all) ? 1 : 0;
    }
  }
  for (std::size_t i = 0; i < count; ++i) outlier[i] = flag[i] != 0;
  return outlier;
}

}  // namespace geoskel
