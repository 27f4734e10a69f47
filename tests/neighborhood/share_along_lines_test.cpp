#include "neighborhood/share_along_lines.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geoskel/neighborhood_graph.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"
#include "neighborhood/two_planar_tubes.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

/// `lines` parallel lines of 100 points along x, 0.1 apart along each and `gap` apart across (the
/// 10 nearest of a line's end reach 1.0 along it), each point jittered by a hundredth of the
/// spacing: twigs a point across.
PointCloud lines_of_points(int lines, double gap) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.001, 0.001);
  PointCloud cloud;
  for (int line = 0; line < lines; ++line) {
    for (int k = 0; k < 100; ++k) {
      cloud.points.push_back({0.1 * k + jitter(rng), gap * line + jitter(rng), jitter(rng)});
    }
  }
  return cloud;
}

PointCloud sampled_cylinder() {
  test::SampleOptions options;
  options.point_count = 20000;
  return test::sample_tube_surface(test::cylinder(8.0, 1.0), options);
}

double share_at_ten(const PointCloud& cloud) {
  return detail::share_along_lines(cloud, detail::find_nearest_neighbors(cloud, 10), 10);
}

TEST(ShareAlongLines, PointsOnLinesAllCount) {
  EXPECT_DOUBLE_EQ(share_at_ten(lines_of_points(6, 1.2)), 1.0);
}

TEST(ShareAlongLines, SampledSurfaceHardlyCounts) {
  EXPECT_LT(share_at_ten(sampled_cylinder()), 0.01);
}

TEST(ShareAlongLines, OrderBeyondTheListsCountsNothing) {
  const PointCloud cloud = lines_of_points(2, 1.2);
  EXPECT_EQ(detail::share_along_lines(cloud, detail::find_nearest_neighbors(cloud, 4), 10), 0.0);
}

TEST(TwigNeighbors, LinesOfPointsGetTheTwigOrder) {
  const PointCloud cloud = lines_of_points(6, 1.2);
  EXPECT_EQ(build_neighborhood_graph(cloud, 0, 10, 24, 3.0, true, 5).neighbor_count, 5);
  EXPECT_EQ(build_neighborhood_graph(cloud, 0, 10, 24, 3.0, true, 0).neighbor_count, 10);
}

TEST(TwigNeighbors, AGivenOrderStays) {
  const PointCloud cloud = lines_of_points(6, 1.2);
  EXPECT_EQ(build_neighborhood_graph(cloud, 8, 10, 24, 3.0, true, 5).neighbor_count, 8);
}

TEST(TwigNeighbors, SampledSurfaceKeepsTheFloor) {
  EXPECT_EQ(build_neighborhood_graph(sampled_cylinder(), 0, 10, 24, 3.0, true, 5).neighbor_count,
            10);
}

TEST(TwigNeighbors, PlanarScanKeepsTheFloorThoughItsContoursAreLines) {
  const PointCloud cloud = test::two_planar_tubes_side_by_side();
  ASSERT_GT(share_at_ten(cloud), 0.02);
  EXPECT_EQ(build_neighborhood_graph(cloud, 0, 10, 24, 3.0, true, 5).neighbor_count, 10);
  EXPECT_EQ(build_neighborhood_graph(cloud, 0, 10, 24, 3.0, false, 5).neighbor_count, 10);
}

}  // namespace
}  // namespace geoskel
