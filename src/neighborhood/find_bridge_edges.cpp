// Bridges between the contours of anisotropic samples (see bridge_edges.hpp).

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>

#include "detail/point_kd_tree.hpp"
#include "geoskel/geodesic_field.hpp"
#include "neighborhood/bridge_edges.hpp"
#include "neighborhood/morton_octree.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel::detail {
namespace {

// sin^2 of the angles that separate "along the line" from "across it".
constexpr double kAlongSin2 = 0.117;  // sin^2(20 degrees)
constexpr double kAcrossSin2 = 0.5;   // sin^2(45 degrees)
// The second side's bridge is left out when it is longer than this many times the first's.
constexpr double kFarSideRatio = 2.0;
// A bridge is dropped when its far end has a contour on the near side closer than this share
// of the bridge's length.
constexpr double kReachBackShare = 0.5;
// ... unless that closer point is on the bridge's own contour, within this many bridge
// lengths of its start along it.
constexpr double kOwnContourDetour = 2.0;

/// The squared sine of the angle between offset d and the unit direction u.
double sin2_to_direction(const Vec3& d, const Vec3& u) {
  const double length2 = dot(d, d);
  if (length2 <= 0.0) return 0.0;
  const double along = dot(d, u);
  return std::max(0.0, 1.0 - along * along / length2);
}

/// The nearest candidate across the line through `point` along `u`, on each side, as directed
/// edges (self, candidate). Returns whether both sides were settled: a second side was seen,
/// bridged or refused as too far. The nearest on the far side more than kFarSideRatio times as
/// far as the near side's is refused: a scan's contours come about evenly spaced, so it lies
/// past the end of this tube (another branch, or a slice beyond a gap).
bool add_bridges_of(std::uint32_t self, const PointCloud& cloud, const Vec3& u,
                    const std::uint32_t* candidates, std::size_t count, std::vector<Edge>& out) {
  const Vec3& point = cloud.points[self];
  Vec3 first_side{};
  double first_length2 = 0.0;
  bool have_first = false;
  for (std::size_t c = 0; c < count; ++c) {
    const std::uint32_t j = candidates[c];
    if (j == self) continue;
    const Vec3 d = cloud.points[j] - point;
    if (sin2_to_direction(d, u) < kAcrossSin2) continue;
    const Vec3 across = d - u * dot(d, u);
    if (have_first && dot(across, first_side) >= 0.0) continue;
    if (have_first && dot(d, d) > kFarSideRatio * kFarSideRatio * first_length2) return true;
    out.emplace_back(self, j);
    if (have_first) return true;
    first_side = across;
    first_length2 = dot(d, d);
    have_first = true;
  }
  return false;
}

/// The point that `to`, looking back across a line along `u` towards `from`, sees on that side
/// nearer than kReachBackShare times the bridge's length, among its `count` nearest
/// `candidates`; kNoVertex if there is none. A bridge joins two neighbouring contours only if each
/// is about the other's nearest on that side. A contour that ends (the last slice through a
/// branch) has nothing of its own tube beyond it, and its search on that side lands on another
/// branch or skips slices; the point it lands on has its own next contour nearer.
std::uint32_t nearer_point_back(std::uint32_t from, std::uint32_t to, const PointCloud& cloud,
                                const Vec3& u, const std::uint32_t* candidates, std::size_t count) {
  const Vec3& origin = cloud.points[to];
  const Vec3 back = cloud.points[from] - origin;
  const Vec3 back_across = back - u * dot(back, u);
  const double limit2 = kReachBackShare * kReachBackShare * dot(back, back);
  for (std::size_t c = 0; c < count; ++c) {
    const std::uint32_t k = candidates[c];
    if (k == to) continue;
    const Vec3 d = cloud.points[k] - origin;
    if (dot(d, d) >= limit2) return kNoVertex;  // candidates come nearest first
    if (sin2_to_direction(d, u) < kAcrossSin2) continue;
    if (dot(d - u * dot(d, u), back_across) > 0.0) return k;
  }
  return kNoVertex;
}

/// Whether `target` is within graph distance `bound` of `start` over the n-nearest-neighbour
/// edges alone (no bridges): on the contour of `start`. Where a contour is long and oblique to
/// the next (a tube cut nearly along its axis), its far end bridges to the next contour at a
/// point that sees a nearer part of the same contour; that bridge is sound.
bool along_own_contour(std::uint32_t start, std::uint32_t target, double bound,
                       const PointCloud& cloud, const NearestNeighborLists& lists, std::size_t n,
                       std::vector<std::pair<float, std::uint32_t>>& reached) {
  // A small search: the settled set is a short run of one contour, so a flat list serves.
  reached.assign(1, {0.0F, start});
  for (std::size_t next = 0; next < reached.size(); ++next) {
    const std::size_t nearest = static_cast<std::size_t>(
        std::min_element(reached.begin() + static_cast<std::ptrdiff_t>(next), reached.end()) -
        reached.begin());
    std::swap(reached[next], reached[nearest]);
    const auto [distance_so_far, v] = reached[next];
    if (v == target) return true;
    for (std::size_t r = 0; r < n; ++r) {
      const std::uint32_t w = lists.indices[v * lists.row_length + r];
      const float through =
          distance_so_far + static_cast<float>(distance(cloud.points[v], cloud.points[w]));
      if (through > bound) continue;
      auto seen = std::find_if(reached.begin(), reached.end(),
                               [w](const auto& entry) { return entry.second == w; });
      if (seen == reached.end()) {
        reached.emplace_back(through, w);
      } else if (seen - reached.begin() > static_cast<std::ptrdiff_t>(next) &&
                 through < seen->first) {
        seen->first = through;
      }
    }
  }
  return false;
}

/// The candidates (self, target) that join neighbouring contours (see nearer_point_back and
/// along_own_contour), each once as a sorted pair (i < j), sorted: the graph does not depend
/// on the thread count. `along_pools` holds the kBridgePool nearest of each point of `along`
/// (sorted), from the first search.
template <class Direction>
std::vector<Edge> reciprocal_bridges(const PointCloud& cloud, const NearestNeighborLists& lists,
                                     std::size_t n, const MortonOctree& index,
                                     const std::vector<std::uint32_t>& along,
                                     const NearestNeighborLists& along_pools,
                                     const std::vector<Edge>& candidates,
                                     const Direction& direction) {
  std::vector<std::uint32_t> targets(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c) targets[c] = candidates[c].second;
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
  // Most targets lie on a contour themselves, so their pools were found already; only the
  // others are searched.
  std::vector<std::uint32_t> others;
  std::set_difference(targets.begin(), targets.end(), along.begin(), along.end(),
                      std::back_inserter(others));
  const std::size_t pool = along_pools.row_length;
  const NearestNeighborLists other_pools = find_nearest_neighbors_of(index, others, pool);
  auto pool_of = [&](std::uint32_t point) {
    const auto a = std::lower_bound(along.begin(), along.end(), point);
    if (a != along.end() && *a == point)
      return along_pools.indices.data() + static_cast<std::size_t>(a - along.begin()) * pool;
    const auto o = std::lower_bound(others.begin(), others.end(), point);
    return other_pools.indices.data() + static_cast<std::size_t>(o - others.begin()) * pool;
  };
  std::vector<char> keep(candidates.size());
  const auto signed_count = static_cast<std::int64_t>(candidates.size());
#pragma omp parallel
  {
    std::vector<std::pair<float, std::uint32_t>> reached;
#pragma omp for schedule(static)
    for (std::int64_t s = 0; s < signed_count; ++s) {
      const auto c = static_cast<std::size_t>(s);
      const auto [from, to] = candidates[c];
      const std::uint32_t blocker =
          nearer_point_back(from, to, cloud, direction(from), pool_of(to), pool);
      const double bound = kOwnContourDetour * distance(cloud.points[from], cloud.points[to]);
      keep[c] =
          blocker == kNoVertex || along_own_contour(from, blocker, bound, cloud, lists, n, reached)
              ? 1
              : 0;
    }
  }
  std::vector<Edge> edges;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (keep[c] != 0)
      edges.emplace_back(std::min(candidates[c].first, candidates[c].second),
                         std::max(candidates[c].first, candidates[c].second));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/// For the points that found a first side but no second one in the wide pool, the second side
/// searched again by distance, as far as it may lie (kFarSideRatio times the first side). A
/// pool of a fixed count reaches a shorter distance the denser the contours: where a tube is
/// cut lengthwise by the slices, the two walls of a slice near its edge face each other across
/// the tube, and at a few hundred points per contour the pool holds little but the point's own
/// wall and the next slice's.
template <class Direction>
void search_far_sides(const PointCloud& cloud, const std::vector<std::uint32_t>& along,
                      const std::vector<std::size_t>& unsettled, const Direction& direction,
                      std::vector<std::vector<Edge>>& per_point) {
  if (unsettled.empty()) return;
  const PointKdTree tree(cloud.points);
  const auto signed_count = static_cast<std::int64_t>(unsettled.size());
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, float>> found;
    std::vector<std::uint32_t> nearest_first;
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t s = 0; s < signed_count; ++s) {
      const std::size_t a = unsettled[static_cast<std::size_t>(s)];
      const std::uint32_t i = along[a];
      const double first = distance(cloud.points[i], cloud.points[per_point[a].front().second]);
      found.clear();
      tree.within(cloud.points[i], kFarSideRatio * first, found);
      // Nearest first, ties by index: the order add_bridges_of expects, whatever the tree's.
      std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) {
        return x.second < y.second || (x.second == y.second && x.first < y.first);
      });
      nearest_first.clear();
      for (const auto& entry : found) nearest_first.push_back(entry.first);
      per_point[a].clear();
      (void)add_bridges_of(i, cloud, direction(i), nearest_first.data(), nearest_first.size(),
                           per_point[a]);
    }
  }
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
  const NearestNeighborLists pool_lists = find_nearest_neighbors_of(index, along, pool - 1);
  for (std::size_t a = 0; a < along.size(); ++a) {
    const std::uint32_t i = along[a];
    const std::uint32_t* row = pool_lists.indices.data() + a * pool_lists.row_length;
    if (!add_bridges_of(i, cloud, direction(i), row, pool - 1, per_point[a]) && wide_pool > pool) {
      per_point[a].clear();
      again.push_back(static_cast<std::uint32_t>(a));
    }
  }
  std::vector<std::uint32_t> again_points(again.size());
  for (std::size_t r = 0; r < again.size(); ++r) again_points[r] = along[again[r]];
  const NearestNeighborLists wide_lists =
      find_nearest_neighbors_of(index, again_points, wide_pool - 1);
  std::vector<std::size_t> unsettled;  // positions in `along`
  for (std::size_t r = 0; r < again.size(); ++r) {
    const std::uint32_t i = again_points[r];
    if (!add_bridges_of(i, cloud, direction(i),
                        wide_lists.indices.data() + r * wide_lists.row_length, wide_pool - 1,
                        per_point[again[r]]) &&
        !per_point[again[r]].empty()) {
      unsettled.push_back(again[r]);
    }
  }
  search_far_sides(cloud, along, unsettled, direction, per_point);
  std::vector<Edge> candidates;
  for (const std::vector<Edge>& bridges : per_point)
    candidates.insert(candidates.end(), bridges.begin(), bridges.end());
  return reciprocal_bridges(cloud, lists, n, index, along, pool_lists, candidates, direction);
}

}  // namespace geoskel::detail
