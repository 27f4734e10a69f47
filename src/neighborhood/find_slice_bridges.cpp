// Edges across the planes of a planar scan (see slice_stack.hpp): each point to its nearest
// point on the plane below and on the plane above, searched in one k-d tree per plane.

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

#include "detail/point_kd_tree.hpp"
#include "geoskel/geodesic_field.hpp"
#include "neighborhood/slice_stack.hpp"

namespace geoskel::detail {
namespace {

// Neighbouring planes farther apart than this many median spacings are not bridged: a gap in
// the stack (slices missing) is a gap in the scan.
constexpr double kMaxPlaneStep = 2.5;
// No bridge is longer than this many plane spacings, however the planes are cut.
constexpr double kMaxBridgeSpacings = 8.0;
// A bridge i -> j is kept when the nearest point k of i's plane to j lies within this share of
// the bridge from i (on a tube crossing the planes, nearly always), or on i's contour: within
// kOwnContourDetour bridge lengths of i over the edges to the kContourOrder nearest points of
// the same plane.
constexpr double kReachBackShare = 0.5;
constexpr double kOwnContourDetour = 2.0;
constexpr std::size_t kContourOrder = 10;
// The last contour's bridge across its own plane may be this many times as long as its bridge
// to the other side, and leaves at more than 45 degrees from the contour (cos^2 below 1/2).
constexpr double kFarSideRatio = 2.0;
constexpr double kAcrossCosine2 = 0.5;

class PlaneIndex {
 public:
  PlaneIndex(const PointCloud& cloud, const SliceStack& stack, std::size_t slice)
      : members_(stack.members.data() + stack.offsets[slice],
                 stack.offsets[slice + 1] - stack.offsets[slice]),
        tree_(points_of(cloud, members_)) {}

  /// The plane's points within `radius` of `query`, as cloud indices with squared distances.
  void within(const Vec3& query, double radius,
              std::vector<std::pair<std::uint32_t, float>>& found) const {
    tree_.within(query, radius, found);
    for (auto& entry : found) entry.first = members_[entry.first];
  }

  /// The plane's point nearest `query` (a cloud index).
  std::uint32_t nearest(const Vec3& query) const {
    std::uint32_t local = 0;
    float squared = 0.0F;
    tree_.nearest(query, 1, &local, &squared);
    return members_[local];
  }

 private:
  static std::vector<Vec3> points_of(const PointCloud& cloud, std::span<const std::uint32_t> ids) {
    std::vector<Vec3> out(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) out[k] = cloud.points[ids[k]];
    return out;
  }

  std::span<const std::uint32_t> members_;
  PointKdTree tree_;
};

std::vector<std::unique_ptr<PlaneIndex>> index_planes(const PointCloud& cloud,
                                                      const SliceStack& stack) {
  std::vector<std::unique_ptr<PlaneIndex>> planes(stack.slice_count());
  const auto signed_count = static_cast<std::int64_t>(planes.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto slice = static_cast<std::size_t>(s);
    planes[slice] = std::make_unique<PlaneIndex>(cloud, stack, slice);
  }
  return planes;
}

/// Scratch space of one thread's searches along a plane.
struct PlaneSearch {
  std::vector<std::pair<float, std::uint32_t>> open;  // (estimate, vertex), a min-heap
  std::unordered_map<std::uint32_t, float> reached;   // vertex -> distance so far
};

/// Whether `target` lies within graph distance `bound` of `start` over the edges to the
/// kContourOrder nearest points of the same plane: on start's contour, not much farther along
/// it than the bound. An A* search towards the target (the straight distance to it is a lower
/// bound of any path), so a patch of a grazing plane costs about the straight path, not the
/// whole disc of the bound around the start.
bool along_own_plane(std::uint32_t start, std::uint32_t target, double bound,
                     const PointCloud& cloud, const NearestNeighborLists& lists,
                     const SliceStack& stack, PlaneSearch& search) {
  const std::size_t order = std::min(lists.row_length, kContourOrder);
  const Vec3& goal = cloud.points[target];
  const std::uint32_t plane = stack.slice_of[start];
  auto estimate = [&](std::uint32_t v, float so_far) {
    return so_far + static_cast<float>(distance(cloud.points[v], goal));
  };
  auto later = [](const auto& a, const auto& b) { return a.first > b.first; };
  search.open.assign(1, {estimate(start, 0.0F), start});
  search.reached.clear();
  search.reached[start] = 0.0F;
  while (!search.open.empty()) {
    std::pop_heap(search.open.begin(), search.open.end(), later);
    const auto [f, v] = search.open.back();
    search.open.pop_back();
    if (v == target) return true;
    const float so_far = search.reached[v];
    if (f > estimate(v, so_far)) continue;  // a stale entry: v was reached shorter since
    for (std::size_t r = 0; r < order; ++r) {
      const std::uint32_t w = lists.indices[v * lists.row_length + r];
      if (stack.slice_of[w] != plane) continue;
      const float through = so_far + static_cast<float>(distance(cloud.points[v], cloud.points[w]));
      const float guess = estimate(w, through);
      if (guess > bound) continue;
      const auto [seen, fresh] = search.reached.try_emplace(w, through);
      if (!fresh && seen->second <= through) continue;
      seen->second = through;
      search.open.emplace_back(guess, w);
      std::push_heap(search.open.begin(), search.open.end(), later);
    }
  }
  return false;
}

/// i's bridge to plane `to` from its own plane `from`, or kNoVertex. The nearest point j there
/// is kept if it looks back to i's contour: its own nearest point k on i's plane is near i, or
/// on i's contour not much farther along it than the bridge is long. Otherwise j's contour
/// continues on i's plane as another contour: j is on another tube (a twig beside i's, or the
/// branch that i's tube ends against).
std::uint32_t bridge_of(std::uint32_t i, const PointCloud& cloud, const NearestNeighborLists& lists,
                        const SliceStack& stack, const PlaneIndex& from, const PlaneIndex& to,
                        double max_length, PlaneSearch& search) {
  const Vec3& start = cloud.points[i];
  const std::uint32_t j = to.nearest(start);
  const double length = distance(start, cloud.points[j]);
  if (length > max_length) return kNoVertex;
  const std::uint32_t k = from.nearest(cloud.points[j]);
  if (distance(start, cloud.points[k]) <= kReachBackShare * length) return j;
  return along_own_plane(i, k, kOwnContourDetour * length, cloud, lists, stack, search) ? j
                                                                                        : kNoVertex;
}

/// The nearest point of i's own plane across i's contour (offset more than 45 degrees from the
/// contour's direction `along`) within `radius`, or kNoVertex. A contour with no bridge on one
/// side is the last one there: the plane grazes a tube running along the planes, and the
/// surface beyond it curves over to the same plane's contour on the tube's far wall, unsampled;
/// or a tube ends past it, and the contour's far side is across the cap.
std::uint32_t across_own_plane(std::uint32_t i, const PointCloud& cloud, const PlaneIndex& own,
                               const Vec3& along, double radius,
                               std::vector<std::pair<std::uint32_t, float>>& found) {
  const Vec3& start = cloud.points[i];
  found.clear();
  own.within(start, radius, found);
  std::uint32_t best = kNoVertex;
  float best_squared = 0.0F;
  for (const auto& [j, squared] : found) {
    if (j == i) continue;
    const Vec3 d = cloud.points[j] - start;
    const double length2 = dot(d, d);
    const double cosine = dot(d, along);
    if (cosine * cosine > kAcrossCosine2 * length2) continue;
    if (best == kNoVertex || squared < best_squared || (squared == best_squared && j < best)) {
      best = j;
      best_squared = squared;
    }
  }
  return best;
}

/// Drops the longer of the two bridges when it is over kFarSideRatio times the shorter: a
/// scan's planes lie about evenly spaced along a tube, so it ends past the start's plane and
/// the longer bridge lands on another branch that crosses the next plane.
void drop_far_side(const Vec3& start, const PointCloud& cloud, std::uint32_t& below,
                   std::uint32_t& above) {
  if (below == kNoVertex || above == kNoVertex) return;
  const double to_below = distance(start, cloud.points[below]);
  const double to_above = distance(start, cloud.points[above]);
  if (to_below > kFarSideRatio * to_above) below = kNoVertex;
  if (to_above > kFarSideRatio * to_below) above = kNoVertex;
}

}  // namespace

SliceBridges find_slice_bridges(const PointCloud& cloud, const NearestNeighborLists& lists,
                                const SliceStack& stack) {
  const std::size_t slices = stack.slice_count();
  if (slices < 2) return {};
  const std::vector<std::unique_ptr<PlaneIndex>> planes = index_planes(cloud, stack);
  const double max_step = kMaxPlaneStep * stack.spacing;
  const double max_length = kMaxBridgeSpacings * stack.spacing;
  // Two slots per member (below, above), so every thread writes its own; a missing side's slot
  // takes the bridge across the member's own plane instead.
  std::vector<std::uint32_t> far_end(2 * stack.members.size(), kNoVertex);
  const auto signed_count = static_cast<std::int64_t>(stack.members.size());
#pragma omp parallel
  {
    std::vector<std::pair<std::uint32_t, float>> found;
    PlaneSearch search;
#pragma omp for schedule(dynamic, 256)
    for (std::int64_t s = 0; s < signed_count; ++s) {
      const auto m = static_cast<std::size_t>(s);
      const std::uint32_t i = stack.members[m];
      const std::uint32_t own = stack.slice_of[i];
      std::uint32_t& below = far_end[2 * m];
      std::uint32_t& above = far_end[2 * m + 1];
      if (own > 0 && stack.heights[own] - stack.heights[own - 1] <= max_step)
        below =
            bridge_of(i, cloud, lists, stack, *planes[own], *planes[own - 1], max_length, search);
      if (own + 1 < slices && stack.heights[own + 1] - stack.heights[own] <= max_step)
        above =
            bridge_of(i, cloud, lists, stack, *planes[own], *planes[own + 1], max_length, search);
      drop_far_side(cloud.points[i], cloud, below, above);
      if ((below == kNoVertex) == (above == kNoVertex)) continue;
      const std::uint32_t other = below == kNoVertex ? above : below;
      const double reach = kFarSideRatio * distance(cloud.points[i], cloud.points[other]);
      (below == kNoVertex ? below : above) = across_own_plane(
          i, cloud, *planes[own], direction_to_nearest(cloud, lists, i), reach, found);
    }
  }
  SliceBridges bridges;
  for (std::size_t m = 0; m < stack.members.size(); ++m) {
    const std::uint32_t i = stack.members[m];
    for (std::size_t side = 0; side < 2; ++side) {
      const std::uint32_t j = far_end[2 * m + side];
      if (j == kNoVertex) continue;
      auto& out =
          stack.slice_of[j] == stack.slice_of[i] ? bridges.within_planes : bridges.between_planes;
      out.emplace_back(std::min(i, j), std::max(i, j));
    }
  }
  for (std::vector<Edge>* edges : {&bridges.between_planes, &bridges.within_planes}) {
    std::sort(edges->begin(), edges->end());
    edges->erase(std::unique(edges->begin(), edges->end()), edges->end());
  }
  return bridges;
}

}  // namespace geoskel::detail
