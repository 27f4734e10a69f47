// The axis point of a section by a circle fit. The barycenter of a section is its axis point
// only when the ring is whole: a ring seen from one side (a single scanner position, the
// shadowed half of a branch) has its barycenter 2r/pi = 0.64 r off the axis toward the scanner.
// A least-squares circle in the section's own plane finds the centre of the arc instead.

#include <Eigen/Dense>
#include <cmath>

#include "detail/median.hpp"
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
// An arc fit (fit_section_arc) may have a radius up to this many times the spread, that of an
// arc of about 80 degrees (1.6 is about 155). It is trusted only where its neighbours along the
// tube agree with it.
constexpr double kMaxArcRadiusOverSpread = 3.0;

SectionCircle fit_circle(std::span<const Vec3> points, Vec3 barycenter, double spread,
                         double max_radius_over_spread) {
  SectionCircle out{barycenter, spread, false};
  if (points.size() < kMinPoints || !(spread > 0.0)) return out;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector3d d(p.x - barycenter.x, p.y - barycenter.y, p.z - barycenter.z);
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> plane(scatter);
  const Eigen::Vector3d u = plane.eigenvectors().col(2);
  const Eigen::Vector3d v = plane.eigenvectors().col(1);
  // Kasa's algebraic fit: x^2 + y^2 = 2 a x + 2 b y + c, linear in (a, b, c).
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
  if (!std::isfinite(radius_squared) || radius_squared <= 0.0) return out;
  const double radius = std::sqrt(radius_squared);
  const Eigen::Vector3d shift = abc(0) * u + abc(1) * v;
  if (radius > max_radius_over_spread * spread || shift.norm() > radius) return out;
  const Vec3 centre{barycenter.x + shift.x(), barycenter.y + shift.y(), barycenter.z + shift.z()};
  std::vector<double> distances;
  distances.reserve(points.size());
  for (const Vec3& p : points) distances.push_back(distance(p, centre));
  std::vector<double> deviations;
  deviations.reserve(points.size());
  for (double d : distances) deviations.push_back(std::abs(d - radius));
  if (median_in_place(deviations) > kMaxMedianDeviation * radius) return out;
  return {centre, median_in_place(distances), true};
}

}  // namespace

SectionCircle fit_section_circle(std::span<const Vec3> points, Vec3 barycenter, double spread) {
  return fit_circle(points, barycenter, spread, kMaxRadiusOverSpread);
}

SectionCircle fit_section_arc(std::span<const Vec3> points, Vec3 barycenter, double spread) {
  return fit_circle(points, barycenter, spread, kMaxArcRadiusOverSpread);
}

}  // namespace geoskel::detail
