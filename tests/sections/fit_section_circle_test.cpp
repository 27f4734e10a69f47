#include "sections/fit_section_circle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace geoskel::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Points on an arc of radius 2 around (1, -1, 3) in a tilted plane, from angle 0 to `span`.
std::vector<Vec3> arc(double span, std::size_t count) {
  const Vec3 centre{1, -1, 3};
  const Vec3 u = Vec3{1, 1, 0} / std::sqrt(2.0);
  const Vec3 v{0, 0, 1};
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < count; ++i) {
    const double a = span * static_cast<double>(i) / static_cast<double>(count - 1);
    points.push_back(centre + (u * std::cos(a) + v * std::sin(a)) * 2.0);
  }
  return points;
}

Vec3 mean_of(const std::vector<Vec3>& points) {
  Vec3 sum;
  for (const Vec3& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

TEST(FitSectionCircle, HalfRingFindsTheAxisNotTheBarycenter) {
  const std::vector<Vec3> half = arc(kPi, 40);
  const Vec3 barycenter = mean_of(half);
  EXPECT_GT(distance(barycenter, Vec3{1, -1, 3}), 1.0);  // 2r/pi = 1.27 off the axis
  const SectionCircle circle = fit_section_circle(half, barycenter, 1.5);
  EXPECT_TRUE(circle.fitted);
  EXPECT_NEAR(distance(circle.centre, Vec3{1, -1, 3}), 0.0, 1e-9);
  EXPECT_NEAR(circle.radius, 2.0, 1e-9);
}

TEST(FitSectionCircle, FullRingKeepsItsCentre) {
  const std::vector<Vec3> ring = arc(2 * kPi * 0.99, 60);
  const SectionCircle circle = fit_section_circle(ring, mean_of(ring), 2.0);
  EXPECT_TRUE(circle.fitted);
  EXPECT_NEAR(distance(circle.centre, Vec3{1, -1, 3}), 0.0, 1e-9);
}

TEST(FitSectionCircle, TwoMergedRingsKeepTheBarycenter) {
  // A figure-eight: two touching rings, as a level set right at a junction.
  std::vector<Vec3> eight;
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * kPi * i / 40.0;
    eight.push_back({-1 + std::cos(a), std::sin(a), 0});
    eight.push_back({1 + std::cos(a), std::sin(a), 0});
  }
  const Vec3 barycenter = mean_of(eight);
  const SectionCircle circle = fit_section_circle(eight, barycenter, 1.0);
  EXPECT_FALSE(circle.fitted);
  EXPECT_EQ(circle.centre, barycenter);
  EXPECT_EQ(circle.radius, 1.0);
}

TEST(FitSectionCircle, TooFewOrDegeneratePointsKeepTheBarycenter) {
  const std::vector<Vec3> few = arc(kPi, 4);
  EXPECT_FALSE(fit_section_circle(few, mean_of(few), 1.0).fitted);
  std::vector<Vec3> line;
  for (int i = 0; i < 20; ++i) line.push_back({0.1 * i, 0, 0});
  EXPECT_FALSE(fit_section_circle(line, mean_of(line), 0.5).fitted);
}

TEST(FitCircleAcross, AnObliqueHalfRingSeenAlongItsAxisFindsTheAxis) {
  // A half ring of the tube of radius 1 around the z axis, cut by the plane z = x: in its own
  // plane it is half an ellipse, whose best circle is off the axis; seen along z it is a circle.
  std::vector<Vec3> points;
  for (int i = 0; i < 40; ++i) {
    const double a = -0.5 * kPi + kPi * i / 39.0;
    points.push_back({std::cos(a), std::sin(a), std::cos(a)});
  }
  const Vec3 barycenter = mean_of(points);
  const SectionCircle across = fit_circle_across(points, barycenter, 1.0, Vec3{0, 0, 1});
  ASSERT_TRUE(across.fitted);
  EXPECT_NEAR(std::hypot(across.centre.x, across.centre.y), 0.0, 1e-9);
  EXPECT_NEAR(across.radius, 1.0, 1e-9);
  const SectionCircle own_plane = fit_section_circle(points, barycenter, 1.0);
  if (own_plane.fitted) {
    EXPECT_GT(std::hypot(own_plane.centre.x, own_plane.centre.y), 0.05);
  }
}

TEST(FitCircleAcross, TwoMergedRingsKeepTheBarycenter) {
  // A figure-eight across the axis, as a level right at a junction, tilted along the axis as an
  // oblique cut: seen along the axis, no circle.
  std::vector<Vec3> eight;
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * kPi * i / 40.0;
    for (const double x : {-1.0, 1.0}) {
      const Vec3 p{x + std::cos(a), std::sin(a), 0.0};
      eight.push_back({p.x, p.y, 0.7 * p.x});
    }
  }
  const Vec3 barycenter = mean_of(eight);
  const SectionCircle across = fit_circle_across(eight, barycenter, 1.0, Vec3{0, 0, 1});
  EXPECT_FALSE(across.fitted);
  EXPECT_EQ(across.centre, barycenter);
}

}  // namespace
}  // namespace geoskel::detail
