#include "sections/fit_section_cylinder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sections/fit_section_circle.hpp"

namespace geoskel::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Points on the cylinder of radius 1 around the z axis, on the half facing +x, in a band of
/// half-width `half_width` around the plane z = x tan(tilt): a level seen from one side that
/// cuts its tube obliquely.
std::vector<Vec3> oblique_half_ring(double tilt, double half_width, std::size_t count) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-0.5 * kPi, 0.5 * kPi);
  std::uniform_real_distribution<double> offset(-half_width, half_width);
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < count; ++i) {
    const double a = angle(random);
    const double x = std::cos(a);
    points.push_back({x, std::sin(a), x * std::tan(tilt) + offset(random)});
  }
  return points;
}

Vec3 mean_of(const std::vector<Vec3>& points) {
  Vec3 sum;
  for (const Vec3& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

double spread_of(const std::vector<Vec3>& points, Vec3 barycenter) {
  std::vector<double> d;
  for (const Vec3& p : points) d.push_back(distance(p, barycenter));
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

/// Distance of p from the z axis.
double off_axis(Vec3 p) { return std::hypot(p.x, p.y); }

TEST(FitSectionCylinder, AnObliqueHalfRingFindsTheAxis) {
  const std::vector<Vec3> points = oblique_half_ring(50.0 * kPi / 180.0, 0.15, 200);
  const Vec3 barycenter = mean_of(points);
  const double spread = spread_of(points, barycenter);
  EXPECT_GT(off_axis(barycenter), 0.5);
  // A circle in the points' own plane is an ellipse's best circle, off the axis.
  const SectionCircle own_plane = fit_section_circle(points, barycenter, spread);
  if (own_plane.fitted) {
    EXPECT_GT(off_axis(own_plane.centre), 0.1);
  }
  // The cylinder, started 10 degrees off the axis, finds it.
  const Vec3 guess = Vec3{std::sin(0.17), 0.0, std::cos(0.17)};
  const SectionCylinder cylinder = fit_section_cylinder(points, barycenter, spread, guess);
  ASSERT_TRUE(cylinder.fitted);
  EXPECT_LT(off_axis(cylinder.centre), 1e-3);
  EXPECT_NEAR(cylinder.radius, 1.0, 1e-3);
  EXPECT_GT(std::abs(cylinder.axis.z), std::cos(1e-3));
  // The centre is the axis point nearest the barycenter.
  EXPECT_NEAR(cylinder.centre.z, barycenter.z, 1e-3);
}

TEST(FitSectionCylinder, PointsOffAnyCylinderAreNotFitted) {
  // Two rings side by side in one plane (a figure eight, as two merged branches).
  std::vector<Vec3> points;
  for (int i = 0; i < 60; ++i) {
    const double a = 2.0 * kPi * i / 60.0;
    points.push_back({std::cos(a) + (i % 2 == 0 ? 1.0 : -1.0), std::sin(a), 0.0});
  }
  const Vec3 barycenter = mean_of(points);
  EXPECT_FALSE(
      fit_section_cylinder(points, barycenter, spread_of(points, barycenter), Vec3{0, 0, 1})
          .fitted);
}

TEST(FitSectionCylinder, TooFewPointsAreNotFitted) {
  const std::vector<Vec3> points = oblique_half_ring(0.0, 0.1, 6);
  const Vec3 barycenter = mean_of(points);
  EXPECT_FALSE(
      fit_section_cylinder(points, barycenter, spread_of(points, barycenter), Vec3{0, 0, 1})
          .fitted);
}

}  // namespace
}  // namespace geoskel::detail
