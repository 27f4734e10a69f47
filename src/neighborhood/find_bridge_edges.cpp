// Bridges between the contours of anisotropic samples (see bridge_edges.hpp).

#include <algorithm>
#include <cmath>

#include "detail/point_kd_tree.hpp"
#include "neighborhood/bridge_edges.hpp"

namespace geoskel::detail {
namespace {

// sin^2 of the angles that separate "along the line" from "across it".
constexpr double kAlongSin2 = 0.117;  // sin^2(20 degrees)
constexpr double kAcrossSin2 = 0.5;   // sin^2(45 degrees)

/// The squared sine of the angle between offset d and the unit direction u.
double sin2_to_direction(const Vec3& d, const Vec3& u) {
  const double length2 = dot(d, d);
  if (length2 <= 0.0) return 0.0;
  const double along = dot(d, u);
  return std::max(0.0, 1.0 - along * along / length2);
}

/// The nearest candidate across the line through `point` along `u`, on each side. Returns how
/// many it found (0, 1 or 2).
int add_bridges_of(std::uint32_t self, const PointCloud& cloud, const Vec3& u,
                   const std::uint32_t* candidates, std::size_t count, std::vector<Edge>& out) {
  const Vec3& point = cloud.points[self];
  Vec3 first_side{};
  bool have_first = false;
  for (std::size_t c = 0; c < count; ++c) {
    const std::uint32_t j = candidates[c];
    if (j == self) continue;
    const Vec3 d = cloud.points[j] - point;
    if (sin2_to_direction(d, u) < kAcrossSin2) continue;
    const Vec3 across = d - u * dot(d, u);
    if (have_first && dot(across, first_side) >= 0.0) continue;
    out.emplace_back(std::min(self, j), std::max(self, j));
    if (have_first) return 2;
    first_side = across;
    have_first = true;
  }
  return have_first ? 1 : 0;
}

}  // namespace

bool neighbors_lie_along_a_line(const Vec3& point, const PointCloud& cloud,
                                const std::uint32_t* neighbors, std::size_t n) {
  if (n < 3) return false;
  const Vec3 first = cloud.points[neighbors[0]] - point;
  const double length = norm(first);
  if (length <= 0.0) return false;
  const Vec3 u = first * (1.0 / length);
  for (std::size_t r = 1; r < n; ++r) {
    if (sin2_to_direction(cloud.points[neighbors[r]] - point, u) > kAlongSin2) return false;
  }
  return true;
}

std::vector<Edge> find_bridge_edges(const PointCloud& cloud, const NearestNeighborLists& lists,
                                    std::size_t n) {
  const std::size_t count = cloud.size();
  const std::size_t pool = std::min(kBridgePool + 1, count);
  const std::size_t wide_pool = std::min(kWideBridgePool + 1, count);
  if (n < 3 || pool <= n + 1) return {};
  std::vector<std::uint32_t> along;
  for (std::size_t i = 0; i < count; ++i) {
    if (neighbors_lie_along_a_line(cloud.points[i], cloud,
                                   lists.indices.data() + i * lists.row_length, n))
      along.push_back(static_cast<std::uint32_t>(i));
  }
  if (along.empty()) return {};

  const PointKdTree tree(cloud.points);
  std::vector<std::vector<Edge>> per_point(along.size());
  const auto signed_count = static_cast<std::int64_t>(along.size());
#pragma omp parallel
  {
    std::vector<std::uint32_t> found(wide_pool);
    std::vector<float> d2(wide_pool);
#pragma omp for schedule(static)
    for (std::int64_t a = 0; a < signed_count; ++a) {
      const std::uint32_t i = along[static_cast<std::size_t>(a)];
      const Vec3 first = cloud.points[lists.indices[i * lists.row_length]] - cloud.points[i];
      const Vec3 u = first * (1.0 / norm(first));
      std::vector<Edge>& bridges = per_point[static_cast<std::size_t>(a)];
      std::size_t got = tree.nearest(cloud.points[i], pool, found.data(), d2.data());
      if (add_bridges_of(i, cloud, u, found.data(), got, bridges) < 2 && wide_pool > pool) {
        // A small contour (near the pole of a cap) is denser than the pool reaches across.
        bridges.clear();
        got = tree.nearest(cloud.points[i], wide_pool, found.data(), d2.data());
        add_bridges_of(i, cloud, u, found.data(), got, bridges);
      }
    }
  }
  std::vector<Edge> edges;
  for (const std::vector<Edge>& bridges : per_point)
    edges.insert(edges.end(), bridges.begin(), bridges.end());
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace geoskel::detail
