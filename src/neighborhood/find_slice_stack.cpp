// Recognising a planar scan (see slice_stack.hpp). The planes' normal is found from the
// nearest-neighbour directions: on a stack of contours every point's nearest neighbour lies on
// its own plane, so those directions span the plane and nothing across it. The heights along
// that normal then fall into a few thin groups, one per plane.

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Dense>

#include "detail/median.hpp"
#include "neighborhood/slice_stack.hpp"

namespace geoskel::detail {
namespace {

// A point's nearest-neighbour direction counts as within the plane below this |cosine| to the
// normal (float32 coordinates of a cloud a thousand spacings wide stay near 1e-4).
constexpr double kInPlaneCosine = 1e-3;
// Share of points whose nearest neighbour must lie within the plane, and share of points that
// must lie on planes of the stack (the rest are strays: outliers, a few points between planes).
constexpr double kInPlaneShare = 0.9;
constexpr double kOnPlaneShare = 0.95;
// Heights closer than this share of the in-plane spacing belong to one plane, and a plane may
// be at most this thick; a surface sampled everywhere has heights as close as its extent over
// the point count, so it forms one thick group and is not a stack.
constexpr double kPlaneThickness = 0.25;
// A group of fewer points than this is strays, not a plane.
constexpr std::size_t kMinPlanePoints = 8;
constexpr std::size_t kMinPlanes = 3;
// Planes closer than this many in-plane spacings are reached by the plain n nearest.
constexpr double kMinAnisotropy = 2.0;
// Below this many points there is no stack worth finding.
constexpr std::size_t kMinPoints = 3 * kMinPlanePoints;

/// The direction least spanned by the nearest-neighbour directions whose |cosine| to
/// `previous` is below `cosine_limit` (all of them for a limit above 1): the smallest
/// eigenvector of their scatter. The directions are computed in each pass, not stored: a few
/// passes over the lists cost less than 24 bytes a point.
struct LeastSpanned {
  Vec3 direction;
  double spread = 0.0;  ///< the sum of the squared cosines to it: the smallest eigenvalue
};

LeastSpanned least_spanned_direction(const PointCloud& cloud, const NearestNeighborLists& lists,
                                     const Vec3& previous, double cosine_limit) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3 u = direction_to_nearest(cloud, lists, i);
    if (std::abs(dot(u, previous)) >= cosine_limit) continue;
    const Eigen::Vector3d e(u.x, u.y, u.z);
    scatter += e * e.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const Eigen::Vector3d n = solver.eigenvectors().col(0);
  // One sign for every run: the largest component positive.
  Eigen::Index largest = 0;
  n.cwiseAbs().maxCoeff(&largest);
  const double sign = n(largest) < 0.0 ? -1.0 : 1.0;
  return {Vec3{sign * n(0), sign * n(1), sign * n(2)}, solver.eigenvalues()(0)};
}

/// Whether the nearest-neighbour directions, spread this much about their least spanned
/// direction, could still have kInPlaneShare of them within the plane of some normal: those
/// add less than kInPlaneCosine^2 each to the sum of squared cosines about any normal, the
/// others at most 1, and no normal has a smaller sum than the least spanned one. An evenly
/// sampled surface fails this after one pass over the lists, without the other two.
bool could_lie_in_planes(double spread, std::size_t count) {
  const double most = ((1.0 - kInPlaneShare) + kInPlaneCosine * kInPlaneCosine) *
                      static_cast<double>(count) * (1.0 + 1e-9);  // rounding
  return spread <= most;
}

std::size_t count_in_plane(const PointCloud& cloud, const NearestNeighborLists& lists,
                           const Vec3& normal) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3 u = direction_to_nearest(cloud, lists, i);
    if (dot(u, u) > 0.0 && std::abs(dot(u, normal)) < kInPlaneCosine) ++count;
  }
  return count;
}

/// The median distance to the nearest neighbour: the spacing along a contour.
double median_nearest_distance(const PointCloud& cloud, const NearestNeighborLists& lists) {
  std::vector<float> distances(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    distances[i] = static_cast<float>(
        distance(cloud.points[lists.indices[i * lists.row_length]], cloud.points[i]));
  }
  return median_in_place(distances);
}

/// The planes as runs of the points sorted by height: a new run starts where the height jumps
/// by more than `gap`. Runs thicker than `gap` or smaller than kMinPlanePoints are not planes;
/// their points stay kNoSlice.
SliceStack group_into_planes(const PointCloud& cloud, const Vec3& normal, double gap) {
  std::vector<std::pair<double, std::uint32_t>> by_height(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    by_height[i] = {dot(cloud.points[i], normal), static_cast<std::uint32_t>(i)};
  std::sort(by_height.begin(), by_height.end());
  SliceStack stack;
  stack.normal = normal;
  stack.slice_of.assign(cloud.size(), kNoSlice);
  stack.offsets.push_back(0);
  std::size_t first = 0;
  while (first < by_height.size()) {
    std::size_t last = first + 1;
    while (last < by_height.size() && by_height[last].first - by_height[last - 1].first <= gap)
      ++last;
    const double thickness = by_height[last - 1].first - by_height[first].first;
    if (last - first >= kMinPlanePoints && thickness <= gap) {
      double sum = 0.0;
      const auto slice = static_cast<std::uint32_t>(stack.heights.size());
      for (std::size_t k = first; k < last; ++k) {
        sum += by_height[k].first;
        stack.members.push_back(by_height[k].second);
        stack.slice_of[by_height[k].second] = slice;
      }
      std::sort(stack.members.begin() + static_cast<std::ptrdiff_t>(stack.offsets.back()),
                stack.members.end());
      stack.heights.push_back(sum / static_cast<double>(last - first));
      stack.offsets.push_back(static_cast<std::uint32_t>(stack.members.size()));
    }
    first = last;
  }
  return stack;
}

double median_plane_spacing(const std::vector<double>& heights) {
  std::vector<double> steps;
  for (std::size_t s = 1; s < heights.size(); ++s) steps.push_back(heights[s] - heights[s - 1]);
  return median_in_place(steps);
}

}  // namespace

std::optional<SliceStack> find_slice_stack(const PointCloud& cloud,
                                           const NearestNeighborLists& lists) {
  const std::size_t count = cloud.size();
  if (count < kMinPoints || lists.row_length == 0) return std::nullopt;
  // Once from every direction, then again from those already near the plane, so that the few
  // points whose nearest neighbour lies across (strays, a plane's last points) do not tilt it.
  const LeastSpanned first = least_spanned_direction(cloud, lists, Vec3{0, 0, 0}, 2.0);
  if (!could_lie_in_planes(first.spread, count)) return std::nullopt;
  const Vec3 normal =
      least_spanned_direction(cloud, lists, first.direction, 10.0 * kInPlaneCosine).direction;
  if (static_cast<double>(count_in_plane(cloud, lists, normal)) <
      kInPlaneShare * static_cast<double>(count))
    return std::nullopt;
  const double in_plane_spacing = median_nearest_distance(cloud, lists);
  if (!(in_plane_spacing > 0.0)) return std::nullopt;
  SliceStack stack = group_into_planes(cloud, normal, kPlaneThickness * in_plane_spacing);
  if (stack.slice_count() < kMinPlanes ||
      static_cast<double>(stack.members.size()) < kOnPlaneShare * static_cast<double>(count))
    return std::nullopt;
  stack.in_plane_spacing = in_plane_spacing;
  stack.spacing = median_plane_spacing(stack.heights);
  if (stack.spacing < kMinAnisotropy * in_plane_spacing) return std::nullopt;
  return stack;
}

}  // namespace geoskel::detail
