// Bridges between the contours of anisotropic samples (see bridge_edges.hpp).

#include <algorithm>
#include <cmath>
#include <optional>

#include "neighborhood/bridge_edges.hpp"
#include "neighborhood/morton_octree.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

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

  std::optional<MortonOctree> own_index;
  if (!lists.index) own_index = build_morton_octree(cloud.points, kNeighborLeafSize);
  const MortonOctree& index = lists.index ? *lists.index : *own_index;
  auto direction = [&](std::uint32_t i) {
    const Vec3 first = cloud.points[lists.indices[i * lists.row_length]] - cloud.points[i];
    return first * (1.0 / norm(first));
  };
  std::vector<std::vector<Edge>> per_point(along.size());
  // A small contour (near the pole of a cap) is denser than the pool reaches across: the
  // points that found fewer than two bridges look again in the wide pool.
  std::vector<std::uint32_t> again;
  {
    const NearestNeighborLists pool_lists = find_nearest_neighbors_of(index, along, pool - 1);
    for (std::size_t a = 0; a < along.size(); ++a) {
      const std::uint32_t i = along[a];
      const std::uint32_t* row = pool_lists.indices.data() + a * pool_lists.row_length;
      if (add_bridges_of(i, cloud, direction(i), row, pool - 1, per_point[a]) < 2 &&
          wide_pool > pool) {
        per_point[a].clear();
        again.push_back(static_cast<std::uint32_t>(a));
      }
    }
  }
  std::vector<std::uint32_t> again_points(again.size());
  for (std::size_t r = 0; r < again.size(); ++r) again_points[r] = along[again[r]];
  const NearestNeighborLists wide_lists =
      find_nearest_neighbors_of(index, again_points, wide_pool - 1);
  for (std::size_t r = 0; r < again.size(); ++r) {
    const std::uint32_t i = again_points[r];
    add_bridges_of(i, cloud, direction(i), wide_lists.indices.data() + r * wide_lists.row_length,
                   wide_pool - 1, per_point[again[r]]);
  }
  std::vector<Edge> edges;
  for (const std::vector<Edge>& bridges : per_point)
    edges.insert(edges.end(), bridges.begin(), bridges.end());
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

}  // namespace geoskel::detail
