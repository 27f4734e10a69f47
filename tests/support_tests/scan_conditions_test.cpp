// The scan conditions of SampleOptions beyond uniform sampling: uneven density, planar
// slices, holes and one-sided scans, each checked for the property it promises.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/synthetic_shapes.hpp"

namespace geoskel::test {
namespace {

SampleOptions with_points(std::size_t count) {
  SampleOptions options;
  options.point_count = count;
  options.seed = 5;
  return options;
}

std::size_t count_between(const PointCloud& cloud, double z0, double z1) {
  return static_cast<std::size_t>(std::count_if(cloud.points.begin(), cloud.points.end(),
                                                [&](Vec3 p) { return p.z >= z0 && p.z < z1; }));
}

TEST(ScanConditions, DensityRatioIsTenBetweenTheEnds) {
  SampleOptions options = with_points(40000);
  options.cap_tips = false;
  options.density_ratio = 10.0;
  const PointCloud cloud = sample_tube_surface(cylinder(10.0, 1.0), options);
  ASSERT_EQ(cloud.size(), 40000u);
  // Density 10^(z/10 - 1): the last unit of length holds 10^0.9 times the first.
  const double low = static_cast<double>(count_between(cloud, 0.0, 1.0));
  const double high = static_cast<double>(count_between(cloud, 9.0, 10.0));
  EXPECT_NEAR(high / low, std::pow(10.0, 0.9), 0.1 * std::pow(10.0, 0.9));
  // Thin end bands: the ratio tends to 10 itself.
  const double first = static_cast<double>(count_between(cloud, 0.0, 0.25));
  const double last = static_cast<double>(count_between(cloud, 9.75, 10.0));
  EXPECT_NEAR(last / first, std::pow(10.0, 0.975), 0.15 * 10.0);
}

TEST(ScanConditions, PlanarScanPointsLieOnSlicePlanes) {
  SampleOptions options = with_points(20000);
  options.cap_tips = false;
  const double length = 10.0;
  const Centerline truth = cylinder(length, 1.0);
  options.slice_spacing = planar_scan_spacing(truth, options, 10.0);
  // Uncapped cylinder along the axis: area 2 pi r L, every normal at 90 degrees to it.
  const double expected = std::sqrt(10.0 * 2.0 * std::numbers::pi * length / 20000.0);
  EXPECT_NEAR(options.slice_spacing, expected, 0.02 * expected);
  options.noise = 0.05;  // noise stays in the slice plane
  const PointCloud cloud = sample_tube_surface(truth, options);
  ASSERT_EQ(cloud.size(), 20000u);
  std::vector<long> planes;
  for (const Vec3 p : cloud.points) {
    const double k = p.z / options.slice_spacing;
    ASSERT_NEAR(k, std::round(k), 1e-9) << p.z;
    planes.push_back(std::lround(k));
  }
  std::sort(planes.begin(), planes.end());
  planes.erase(std::unique(planes.begin(), planes.end()), planes.end());
  // In-slice spacing: the contour length over the points on it, a tenth of the slice spacing.
  const double contour = 2.0 * std::numbers::pi * static_cast<double>(planes.size());
  const double in_slice = contour / 20000.0;
  EXPECT_NEAR(in_slice / options.slice_spacing, 0.1, 0.01);
}

TEST(ScanConditions, NoPointInsideAHole) {
  SampleOptions options = with_points(20000);
  options.hole_count = 6;
  options.hole_radius = 0.6;
  const Centerline truth = y_junction(6.0, 6.0, 0.6, 1.0);
  const auto holes = surface_holes(truth, options);
  ASSERT_EQ(holes.size(), 6u);
  const PointCloud cloud = sample_tube_surface(truth, options);
  ASSERT_EQ(cloud.size(), 20000u);
  for (const auto& hole : holes) {
    EXPECT_NEAR(hole.radius, 0.6, 1e-12);
    std::size_t rim = 0;
    for (const Vec3 p : cloud.points) {
      ASSERT_GE(distance(p, hole.center), hole.radius);
      rim += distance(p, hole.center) < 1.5 * hole.radius ? 1 : 0;
    }
    EXPECT_GT(rim, 0u) << "a hole in the surface, not off it";
  }
  // The same seed gives the same holes; no holes without a count.
  EXPECT_EQ(surface_holes(truth, options)[3].center, holes[3].center);
  EXPECT_TRUE(surface_holes(truth, with_points(100)).empty());
}

TEST(ScanConditions, OneSidedScanSeesOnlyTheFrontHalf) {
  SampleOptions options = with_points(10000);
  options.view_direction = {1, 0, 0};
  const PointCloud cloud = sample_tube_surface(cylinder(10.0, 1.0), options);
  ASSERT_EQ(cloud.size(), 10000u);
  std::size_t front = 0;
  for (const Vec3 p : cloud.points) {
    ASSERT_GT(p.x, 0.0);
    front += p.x > 0.5 ? 1 : 0;
  }
  EXPECT_GT(front, 5000u);  // the whole front half, not a strip
}

TEST(ScanConditions, DefaultsChangeNothing) {
  // The new conditions off give the same bytes as before they existed: the same stream.
  SampleOptions options = with_points(3000);
  options.noise = 0.05;
  const PointCloud a = sample_tube_surface(star(5, 6.0, 1.0), options);
  options.density_ratio = 1.0;
  options.hole_count = 0;
  const PointCloud b = sample_tube_surface(star(5, 6.0, 1.0), options);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]);
}

TEST(ScanConditions, TrunkWithTwigHasThickAndThinParts) {
  const Centerline truth = trunk_with_twig(10.0, 1.0, 6.0, 0.25);
  EXPECT_EQ(truth_branch_node_count(truth), 1u);
  EXPECT_EQ(truth_endpoint_count(truth), 3u);
  double thinnest = 1.0;
  for (const auto& node : truth.nodes) thinnest = std::min(thinnest, node.radius);
  EXPECT_EQ(thinnest, 0.25);
  EXPECT_EQ(sample_tube_surface(truth, with_points(2000)).size(), 2000u);
}

TEST(ScanConditions, RejectsBadOptions) {
  SampleOptions options = with_points(10);
  options.density_ratio = 0.5;
  EXPECT_THROW(sample_tube_surface(cylinder(1, 1), options), std::invalid_argument);
  options = with_points(10);
  options.slice_spacing = -1.0;
  EXPECT_THROW(sample_tube_surface(cylinder(1, 1), options), std::invalid_argument);
}

}  // namespace
}  // namespace geoskel::test
