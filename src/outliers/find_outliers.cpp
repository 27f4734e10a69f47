// Outliers by local spacing: the distance to the k-th nearest neighbour against the same
// distance at those neighbours and over the whole cloud.

#include "geoskel/outliers.hpp"

#include <algorithm>
#include <cmath>

#include "detail/median.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"
#include "outliers/find_outliers_in_lists.hpp"

namespace geoskel {

namespace detail {

std::size_t outlier_test_size(std::size_t count, const OutlierOptions& options) {
  return std::min<std::size_t>(static_cast<std::size_t>(std::max(1, options.neighbor_count)),
                               count > 0 ? count - 1 : 0);
}

std::vector<bool> find_outliers_in_lists(const PointCloud& cloud, const NearestNeighborLists& lists,
                                         const OutlierOptions& options) {
  const std::size_t count = cloud.size();
  std::vector<bool> outlier(count, false);
  const std::size_t k = outlier_test_size(count, options);
  if (options.local_ratio <= 0.0 || count < 3 || k == 0) return outlier;
  const std::size_t row = lists.row_length;
  std::vector<double> spacing(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    spacing[i] = distance(cloud.points[i], cloud.points[lists.indices[i * row + k - 1]]);
  }
  std::vector<double> all = spacing;
  const double global = median_in_place(all);
  std::vector<char> flag(count, 0);
#pragma omp parallel
  {
    std::vector<double> around(k);
#pragma omp for schedule(static)
    for (std::int64_t s = 0; s < signed_count; ++s) {
      const auto i = static_cast<std::size_t>(s);
      for (std::size_t r = 0; r < k; ++r) around[r] = spacing[lists.indices[i * row + r]];
      const double local = small_median_in_place(around);
      const bool sparse_beside_dense = spacing[i] > options.local_ratio * local;
      const bool far_from_all = spacing[i] > options.global_ratio * global;
      flag[i] = (sparse_beside_dense || far_from_all) ? 1 : 0;
    }
  }
  for (std::size_t i = 0; i < count; ++i) outlier[i] = flag[i] != 0;
  return outlier;
}

}  // namespace detail

std::vector<bool> find_outliers(const PointCloud& cloud, const OutlierOptions& options) {
  const std::size_t k = detail::outlier_test_size(cloud.size(), options);
  if (options.local_ratio <= 0.0 || cloud.size() < 3 || k == 0) {
    return std::vector<bool>(cloud.size(), false);
  }
  return detail::find_outliers_in_lists(cloud, detail::find_nearest_neighbors(cloud, k), options);
}

}  // namespace geoskel
