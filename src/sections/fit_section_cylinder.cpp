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
// The solver stops when a step changes the parameters (or the residuals) by this share: a
// thousandth of a radius is far below the scatter of any scan, and on the 1M-point benchmark
// tree it took 4.6 iterations a fit where Eigen's default (1.5e-8) took 8.5, for skeletons the
// same within 0.035 r. Its start is close: the circle across the chain's axis.
constexpr double kTolerance = 1e-3;
constexpr int kMaxEvaluations = 100;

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

/// The median of |distance to the axis - radius| over the points, as a share of the radius.
double median_deviation(const std::vector<Vector3>& points, const Vector3& point,
                        const Vector3& direction, double radius) {
  std::vector<double> deviations(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    deviations[i] = std::abs(distance_to_line(points[i], point, direction) - radius);
  return median_in_place(deviations) / radius;
}

/// The residuals (distance to the axis minus the radius) and their Jacobian, analytic: with
/// w = p - c, q its part across the axis and rho = |q|, d rho / d c = -q / rho and, for the tilt
/// n of the unnormalised direction, d rho / d n = -(w . d) q / (rho |n|).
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

  int df(const InputType& x, JacobianType& jacobian) const {
    const Vector3 point = frame_.point(x);
    const Vector3 tilt = frame_.along + x(2) * frame_.u + x(3) * frame_.v;
    const double tilt_length = tilt.norm();
    const Vector3 direction = tilt / tilt_length;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const Vector3 w = points_[i] - point;
      const double along = w.dot(direction);
      const Vector3 q = w - along * direction;
      const double rho = q.norm();
      if (rho > 0.0) {
        const double qu = q.dot(frame_.u) / rho;
        const double qv = q.dot(frame_.v) / rho;
        jacobian(row, 0) = -qu;
        jacobian(row, 1) = -qv;
        jacobian(row, 2) = -along * qu / tilt_length;
        jacobian(row, 3) = -along * qv / tilt_length;
      } else {
        jacobian.row(row).head<4>().setZero();
      }
      jacobian(row, 4) = -1.0;
    }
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
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  x(4) = start.radius;
  CylinderResiduals residuals(local, frame);
  Eigen::LevenbergMarquardt<CylinderResiduals> solver(residuals);
  solver.setMaxfev(kMaxEvaluations);
  solver.setXtol(kTolerance);
  solver.setFtol(kTolerance);
  solver.minimize(x);
  if (!x.allFinite() || !(x(4) > 0.0)) return out;
  const double radius = x(4);
  const Vector3 point = frame.point(x);
  const Vector3 direction = frame.direction(x);
  if (direction.dot(frame.along) < std::cos(kMaxTurnDegrees * std::numbers::pi / 180.0)) return out;
  if (radius > kMaxRadiusOverSpread * spread) return out;
  const Vector3 centre = point + (eigen_of(barycenter) - point).dot(direction) * direction;
  if ((centre - eigen_of(barycenter)).norm() > radius) return out;
  if (median_deviation(local, point, direction, radius) > kMaxMedianDeviation) return out;
  return {vec_of(centre), vec_of(direction), radius, true};
}

}  // namespace geoskel::detail
