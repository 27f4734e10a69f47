// The axis of a tube through a stretch of its surface, by a cylinder fit. A level set cuts its
// tube across only where the geodesic front runs along the tube: on a tube seen from one side,
// around a bend or on a twisted strip the front runs obliquely, and a circle fitted in the
// section's own plane (or in any one plane) is an ellipse's best circle, off the axis by up to
// half a radius (0.2-0.6 r on the one-sided helix of the quality suite). The cylinder does not
// depend on how the section cuts it.

#include "sections/fit_section_cylinder.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/LevenbergMarquardt>
#include <unsupported/Eigen/NumericalDiff>
#include <vector>

#include "detail/median.hpp"
#include "sections/fit_section_circle.hpp"

namespace geoskel::detail {
namespace {

// Trusted only where the points lie on it (median deviation, as a share of its radius, as for
// the circle fits), its radius is that of an arc of at least about 80 degrees, its axis turned
// less than this from the guess along the chain, and its axis within a radius of the
// barycenter.
constexpr double kMaxMedianDeviation = 0.12;
constexpr double kMaxRadiusOverSpread = 3.0;
constexpr double kMaxTurnDegrees = 30.0;
constexpr std::size_t kMinPoints = 12;
constexpr int kMaxEvaluations = 400;

using Vector3 = Eigen::Vector3d;

Vector3 eigen_of(Vec3 p) { return {p.x, p.y, p.z}; }
Vec3 vec_of(const Vector3& p) { return {p.x(), p.y(), p.z()}; }

/// The cylinder's parameters, relative to the starting circle: the axis point's offset in the
/// plane across the guess (2), the axis tilt in that plane (2) and the radius (1).
struct Frame {
  Vector3 origin;
  Vector3 along;
  Vector3 u;
  Vector3 v;

  Vector3 point(const Eigen::VectorXd& x) const { return origin + x(0) * u + x(1) * v; }
  Vector3 direction(const Eigen::VectorXd& x) const {
    return (along + x(2) * u + x(3) * v).normalized();
  }
};

double distance_to_line(const Vector3& p, const Vector3& point, const Vector3& direction) {
  return (p - point).cross(direction).norm();
}

struct CylinderResiduals : Eigen::DenseFunctor<double> {
  CylinderResiduals(const std::vector<Vector3>& points, const Frame& frame)
      : Eigen::DenseFunctor<double>(5, static_cast<int>(points.size())),
        points_(points),
        frame_(frame) {}

  int operator()(const InputType& x, ValueType& residuals) const {
    const Vector3 point = frame_.point(x);
    const Vector3 direction = frame_.direction(x);
    for (std::size_t i = 0; i < points_.size(); ++i)
      residuals(static_cast<Eigen::Index>(i)) =
          distance_to_line(points_[i], point, direction) - x(4);
    return 0;
  }

 private:
  const std::vector<Vector3>& points_;
  Frame frame_;
};

}  // namespace

SectionCylinder fit_section_cylinder(std::span<const Vec3> points, Vec3 barycenter, double spread,
                                     Vec3 axis_guess) {
  SectionCylinder out;
  if (points.size() < kMinPoints || !(spread > 0.0)) return out;
  const SectionCircle start = circle_across(points, barycenter, axis_guess);
  if (!(start.radius > 0.0)) return out;
  Frame frame;
  frame.origin = eigen_of(start.centre);
  frame.along = eigen_of(axis_guess).normalized();
  frame.u = frame.along.unitOrthogonal();
  frame.v = frame.along.cross(frame.u);
  std::vector<Vector3> local(points.size());
  std::transform(points.begin(), points.end(), local.begin(), eigen_of);
  CylinderResiduals residuals(local, frame);
  Eigen::NumericalDiff<CylinderResiduals> differences(residuals);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<CylinderResiduals>> solver(differences);
  solver.setMaxfev(kMaxEvaluations);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  x(4) = start.radius;
  solver.minimize(x);
  if (!x.allFinite() || !(x(4) > 0.0)) return out;
  const double radius = x(4);
  const Vector3 point = frame.point(x);
  const Vector3 direction = frame.direction(x);
  if (direction.dot(frame.along) < std::cos(kMaxTurnDegrees * std::numbers::pi / 180.0)) return out;
  if (radius > kMaxRadiusOverSpread * spread) return out;
  const Vector3 centre = point + (eigen_of(barycenter) - point).dot(direction) * direction;
  if ((centre - eigen_of(barycenter)).norm() > radius) return out;
  std::vector<double> deviations(local.size());
  for (std::size_t i = 0; i < local.size(); ++i)
    deviations[i] = std::abs(distance_to_line(local[i], point, direction) - radius);
  if (median_in_place(deviations) > kMaxMedianDeviation * radius) return out;
  return {vec_of(centre), vec_of(direction), radius, true};
}

}  // namespace geoskel::detail
