#include "neighborhood/share_along_lines.hpp"

#include <Eigen/Dense>
#include <cstdint>
#include <vector>

#include "detail/scatter_matrix.hpp"

namespace geoskel::detail {
namespace {

// The second widest variance of a line of points, at most, as a share of the widest. On the
// 10 nearest: a point on a sampled surface spreads its neighbours over a patch (the widest two
// variances within 2-3x of each other), a point on a twig one point across along the twig.
constexpr double kLineSpread = 0.1;

/// Whether the point and its `order` nearest neighbours spread along one line; `group` is
/// scratch space for their positions.
bool spreads_along_a_line(const PointCloud& cloud, std::size_t point,
                          const std::uint32_t* neighbors, std::size_t order,
                          std::vector<Vec3>& group) {
  group.assign(1, cloud.points[point]);
  for (std::size_t r = 0; r < order; ++r) group.push_back(cloud.points[neighbors[r]]);
  Vec3 sum{0, 0, 0};
  for (const Vec3& p : group) sum += p;
  const Vec3 mean = sum / static_cast<double>(group.size());
  // computeDirect: the closed form for 3x3, several times faster than the iterative solver,
  // and accurate enough for a ratio of eigenvalues an order of magnitude apart.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(scatter_matrix(group, mean), Eigen::EigenvaluesOnly);
  const Eigen::Vector3d& variance = solver.eigenvalues();  // ascending
  return variance(2) > 0.0 && variance(1) < kLineSpread * variance(2);
}

}  // namespace

double share_along_lines(const PointCloud& cloud, const NearestNeighborLists& lists,
                         std::size_t order) {
  const std::size_t count = cloud.size();
  if (count == 0 || order < 2 || order > lists.row_length) return 0.0;
  std::int64_t along = 0;
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel reduction(+ : along)
  {
    std::vector<Vec3> group;
#pragma omp for schedule(static)
    for (std::int64_t s = 0; s < signed_count; ++s) {
      const auto i = static_cast<std::size_t>(s);
      const std::uint32_t* neighbors = lists.indices.data() + i * lists.row_length;
      if (spreads_along_a_line(cloud, i, neighbors, order, group)) ++along;
    }
  }
  return static_cast<double>(along) / static_cast<double>(count);
}

}  // namespace geoskel::detail
