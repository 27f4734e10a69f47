#include "sections/distinct_rings.hpp"

#include <algorithm>
#include <cmath>

#include "detail/median.hpp"

namespace geoskel::detail {
namespace {

// The widest gap a whole ring may show around its centre. The rings of sibling twigs beside a
// crotch go all the way round; an arc of one ring, cut off by the thinner band, or a ring seen
// from one side, leaves half the circle open. Without this test such arcs passed as rings on
// the quality suite: the half torus planar scan went 0.077 -> 0.189 r, the U's 0.056 -> 0.219 r.
constexpr double kMaxRingGap = 2.0 * 3.14159265358979323846 / 3.0;
// Another piece's points lie on a circle when their median distance from it is under this share
// of its radius. Two pieces of one ring lie within noise of each other's circle; the rings of two
// tubes at least a radius apart. 0.5 and 1.0 split the same cases of the suite.
constexpr double kApart = 0.5;

/// The median distance of the points from the circle, in its radii.
double median_gap(std::span<const Vec3> points, const SectionCircle& circle) {
  std::vector<double> gaps;
  gaps.reserve(points.size());
  for (const Vec3& p : points) gaps.push_back(std::abs(distance(p, circle.centre) - circle.radius));
  return median_in_place(gaps) / circle.radius;
}

/// The points' mean.
Vec3 barycenter_of(std::span<const Vec3> points) {
  Vec3 sum;
  for (const Vec3& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

}  // namespace

SectionCircle circle_through(std::span<const Vec3> points) {
  if (points.empty()) return {};
  const Vec3 barycenter = barycenter_of(points);
  return fit_section_circle(points, barycenter, median_distance(points, barycenter));
}

bool is_whole_ring(std::span<const Vec3> points, const SectionCircle& circle) {
  if (!circle.fitted || points.size() < 3) return false;
  const auto [u, v] = best_fit_plane(points, barycenter_of(points));
  std::vector<double> angles;
  angles.reserve(points.size());
  for (const Vec3& p : points) {
    const Vec3 d = p - circle.centre;
    angles.push_back(std::atan2(dot(d, v), dot(d, u)));
  }
  std::sort(angles.begin(), angles.end());
  double widest = angles.front() + 2.0 * 3.14159265358979323846 - angles.back();
  for (std::size_t k = 1; k < angles.size(); ++k)
    widest = std::max(widest, angles[k] - angles[k - 1]);
  return widest < kMaxRingGap;
}

bool rings_apart(const RingPiece& a, const RingPiece& b) {
  return median_gap(a.points, b.circle) > kApart && median_gap(b.points, a.circle) > kApart;
}

}  // namespace geoskel::detail
