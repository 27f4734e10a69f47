// The axis point of a section by a circle fit. The barycenter of a section is its axis point
// only when the ring is whole: a ring seen from one side (a single scanner position, the
// shadowed half of a branch) has its barycenter 2r/pi = 0.64 r off the axis toward the scanner.
// A least-squares circle in the section's own plane finds the centre of the arc instead; where
// the tube's direction is known (along the linked chains), the circle across that direction
// does so however obliquely the level cuts the tube.

#include <Eigen/Dense>
#include <cmath>
#include <utility>
#include <vector>

#include "detail/median.hpp"
#include "detail/scatter_matrix.hpp"
#include "sections/fit_section_circle.hpp"

namespace geoskel::detail {
namespace {

// A fit is trusted only when it looks like an arc of the tube: its radius close to the spread
// of the points and its centre no farther than one radius from their barycenter. Merged rings
// at a junction or a section bent over a tight curve fail this and keep the barycenter.
constexpr double kMaxRadiusOverSpread = 1.6;
// ... and when the points lie on it: the median deviation from the circle, as a share of its
// radius (noise of 10 % of r stays well below this; a figure-eight of two merged rings does not).
constexpr double kMaxMedianDeviation = 0.12;
constexpr std::size_t kMinPoints = 8;
// fit_circle_across is the fallback where no cylinder fits a stretch of the tube (a tight bend,
// the last sections before a tip or a junction): it may be a shorter arc (up to 3x the spread,
// about 80 degrees), but its points must lie on it twice as closely as a trusted section
// circle's, and there must be a few more of them. At 12 % it took the U's noisy rows 0.01-0.02 r
// worse; at 6 % no row lost more than 0.007 r.
constexpr double kMaxAcrossRadiusOverSpread = 3.0;
constexpr double kMaxAcrossDeviation = 0.06;
constexpr std::size_t kMinAcrossPoints = 12;

/// The eigen-decomposition of the points' scatter about `centre` (eigenvalues ascending).
Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> scatter_about(std::span<const Vec3> points,
                                                             Vec3 centre) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter_matrix(points, centre));
}

/// The plane of the points' two widest directions, as two unit vectors.
std::pair<Eigen::Vector3d, Eigen::Vector3d> widest_directions(std::span<const Vec3> points,
                                                              Vec3 barycenter) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> plane = scatter_about(points, barycenter);
  return {plane.eigenvectors().col(2), plane.eigenvectors().col(1)};
}

/// Two unit vectors spanning the plane across `axis`.
std::pair<Eigen::Vector3d, Eigen::Vector3d> plane_normal_to(Vec3 axis) {
  const Eigen::Vector3d t = Eigen::Vector3d(axis.x, axis.y, axis.z).normalized();
  const Eigen::Vector3d u = t.unitOrthogonal();
  return {u, t.cross(u)};
}

/// Kasa's algebraic circle in the plane spanned by u and v through the barycenter:
/// x^2 + y^2 = 2 a x + 2 b y + c, linear in (a, b, c). The radius is 0 where there is none.
SectionCircle kasa_circle(std::span<const Vec3> points, Vec3 barycenter, const Eigen::Vector3d& u,
                          const Eigen::Vector3d& v) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector3d d(p.x - barycenter.x, p.y - barycenter.y, p.z - barycenter.z);
    const Eigen::Vector3d row(2.0 * d.dot(u), 2.0 * d.dot(v), 1.0);
    const double x = d.dot(u);
    const double y = d.dot(v);
    normal += row * row.transpose();
    rhs += row * (x * x + y * y);
  }
  const Eigen::Vector3d abc = normal.ldlt().solve(rhs);
  const double radius_squared = abc(2) + abc(0) * abc(0) + abc(1) * abc(1);
  if (!std::isfinite(radius_squared) || radius_squared <= 0.0) return {barycenter, 0.0, false};
  const Eigen::Vector3d shift = abc(0) * u + abc(1) * v;
  return {{barycenter.x + shift.x(), barycenter.y + shift.y(), barycenter.z + shift.z()},
          std::sqrt(radius_squared),
          true};
}

}  // namespace

std::pair<Vec3, Vec3> best_fit_plane(std::span<const Vec3> points, Vec3 barycenter) {
  const auto [u, v] = widest_directions(points, barycenter);
  return {{u.x(), u.y(), u.z()}, {v.x(), v.y(), v.z()}};
}

std::optional<Vec3> principal_direction(std::span<const Vec3> points) {
  if (points.empty()) return std::nullopt;
  Vec3 sum{0, 0, 0};
  for (const Vec3& p : points) sum = sum + p;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver =
      scatter_about(points, sum / static_cast<double>(points.size()));
  if (!(solver.eigenvalues()(2) > 0.0)) return std::nullopt;
  const Eigen::Vector3d axis = solver.eigenvectors().col(2);
  return Vec3{axis.x(), axis.y(), axis.z()};
}

double median_distance(std::span<const Vec3> points, Vec3 to) {
  std::vector<double> distances;
  distances.reserve(points.size());
  for (const Vec3& p : points) distances.push_back(distance(p, to));
  return median_in_place(distances);
}

SectionCircle fit_section_circle(std::span<const Vec3> points, Vec3 barycenter, double spread) {
  SectionCircle out{barycenter, spread, false};
  if (points.size() < kMinPoints || !(spread > 0.0)) return out;
  const auto [u, v] = widest_directions(points, barycenter);
  const SectionCircle circle = kasa_circle(points, barycenter, u, v);
  if (!circle.fitted) return out;
  const double radius = circle.radius;
  const Vec3 centre = circle.centre;
  if (radius > kMaxRadiusOverSpread * spread || distance(centre, barycenter) > radius) return out;
  std::vector<double> distances;
  distances.reserve(points.size());
  for (const Vec3& p : points) distances.push_back(distance(p, centre));
  std::vector<double> deviations;
  deviations.reserve(points.size());
  for (double d : distances) deviations.push_back(std::abs(d - radius));
  if (median_in_place(deviations) > kMaxMedianDeviation * radius) return out;
  return {centre, median_in_place(distances), true};
}

SectionCircle circle_across(std::span<const Vec3> points, Vec3 barycenter, Vec3 axis) {
  const auto [u, v] = plane_normal_to(axis);
  return kasa_circle(points, barycenter, u, v);
}

SectionCircle fit_circle_across(std::span<const Vec3> points, Vec3 barycenter, double spread,
                                Vec3 axis) {
  SectionCircle out{barycenter, spread, false};
  if (points.size() < kMinAcrossPoints || !(spread > 0.0)) return out;
  const SectionCircle circle = circle_across(points, barycenter, axis);
  if (!circle.fitted || circle.radius > kMaxAcrossRadiusOverSpread * spread ||
      distance(circle.centre, barycenter) > circle.radius)
    return out;
  if (median_deviation_across(points, circle, axis) > kMaxAcrossDeviation * circle.radius)
    return out;
  return circle;
}

double median_deviation_across(std::span<const Vec3> points, const SectionCircle& circle,
                               Vec3 axis) {
  if (points.empty()) return 0.0;
  const auto [u, v] = plane_normal_to(axis);
  std::vector<double> deviations;
  deviations.reserve(points.size());
  for (const Vec3& p : points) {
    const Eigen::Vector3d d(p.x - circle.centre.x, p.y - circle.centre.y, p.z - circle.centre.z);
    deviations.push_back(std::abs(std::hypot(d.dot(u), d.dot(v)) - circle.radius));
  }
  return median_in_place(deviations);
}

}  // namespace geoskel::detail
