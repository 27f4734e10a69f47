// Planar scans recognised as stacks of planes, and the bridges between their contours.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "geoskel/extract_skeleton.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "neighborhood/slice_stack.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"
#include "two_planar_tubes.hpp"

namespace geoskel {
namespace {

/// The shape sampled only on planes normal to `axis`, `ratio` times denser within them than
/// across (planar_scan_spacing's ratio).
PointCloud planar_scan_of(const test::Centerline& truth, std::size_t points, Vec3 axis,
                          double ratio = 10.0, std::uint64_t seed = 1) {
  test::SampleOptions options;
  options.point_count = points;
  options.seed = seed;
  options.slice_axis = axis / norm(axis);
  options.slice_spacing = test::planar_scan_spacing(truth, options, ratio);
  return test::sample_tube_surface(truth, options);
}

std::optional<detail::SliceStack> stack_of(const PointCloud& cloud) {
  return detail::find_slice_stack(cloud, detail::find_nearest_neighbors(cloud, 12));
}

/// cylinder(10, 1) scanned on planes normal to z, with the spacing of its planes.
struct ScannedCylinder {
  PointCloud cloud;
  double spacing = 0.0;
};

ScannedCylinder scanned_cylinder(double outlier_fraction = 0.0) {
  test::SampleOptions options;
  options.point_count = 20000;
  options.outlier_fraction = outlier_fraction;
  const test::Centerline truth = test::cylinder(10.0, 1.0);
  options.slice_spacing = test::planar_scan_spacing(truth, options, 10.0);
  return {test::sample_tube_surface(truth, options), options.slice_spacing};
}

TEST(FindSliceStack, FindsThePlanesOfAPlanarScanWithTheirSpacing) {
  const auto [cloud, spacing] = scanned_cylinder();
  const auto stack = stack_of(cloud);
  ASSERT_TRUE(stack.has_value());
  EXPECT_NEAR(stack->normal.z, 1.0, 1e-9);
  EXPECT_NEAR(stack->spacing, spacing, 1e-6 * spacing);
  EXPECT_GT(stack->spacing, 10.0 * stack->in_plane_spacing);
  EXPECT_EQ(stack->members.size(), cloud.size());
  ASSERT_EQ(stack->offsets.size(), stack->slice_count() + 1);
  for (std::size_t s = 0; s < stack->slice_count(); ++s) {
    for (std::uint32_t m = stack->offsets[s]; m < stack->offsets[s + 1]; ++m) {
      const std::uint32_t i = stack->members[m];
      ASSERT_EQ(stack->slice_of[i], s);
      EXPECT_NEAR(cloud.points[i].z, stack->heights[s], 1e-9);
    }
  }
}

TEST(FindSliceStack, FindsTiltedPlanes) {
  const Vec3 axis = Vec3{1.0, 2.0, 3.0} / norm(Vec3{1.0, 2.0, 3.0});
  const auto stack = stack_of(planar_scan_of(test::half_torus(4.0, 1.0), 20000, axis));
  ASSERT_TRUE(stack.has_value());
  EXPECT_GT(std::abs(dot(stack->normal, axis)), 1.0 - 1e-6);
}

TEST(FindSliceStack, StrayPointsBetweenThePlanesDoNotHideThem) {
  const auto [cloud, spacing] = scanned_cylinder(0.01);
  const auto stack = stack_of(cloud);
  ASSERT_TRUE(stack.has_value());
  EXPECT_NEAR(stack->normal.z, 1.0, 1e-6);
  EXPECT_NEAR(stack->spacing, spacing, 1e-6 * spacing);
  std::size_t strays = 0;
  for (std::uint32_t s : stack->slice_of) strays += s == detail::kNoSlice ? 1 : 0;
  EXPECT_GT(strays, 150u);  // most of the 200 outliers lie off every plane
  EXPECT_LE(strays, 200u);
}

TEST(FindSliceStack, NoneOnAnEvenSurfaceSample) {
  test::SampleOptions options;
  options.point_count = 20000;
  const PointCloud tree = test::sample_tube_surface(test::random_tree({}), options);
  EXPECT_FALSE(stack_of(tree).has_value());
  EXPECT_EQ(build_neighborhood_graph(tree, 0, 10, 24, 3.0, true).plane_count, 0u);
  EXPECT_FALSE(stack_of(test::sample_tube_surface(test::cylinder(10.0, 1.0), options)));
}

TEST(FindSliceStack, NoneWherePlanesLieAsCloseAsThePointsOnThem) {
  // The plain n nearest reach the next plane there.
  EXPECT_FALSE(stack_of(planar_scan_of(test::cylinder(10.0, 1.0), 20000, {0, 0, 1}, 0.5)));
}

TEST(FindSliceStack, NoneForTooFewPoints) {
  PointCloud cloud;
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 5; ++i) cloud.points.push_back({0.01 * i, 0.0, 1.0 * k});
  }
  EXPECT_FALSE(stack_of(cloud).has_value());
}

/// A bridge's end points lie on which side of x = split.
std::size_t bridges_across(const std::vector<detail::Edge>& bridges, const PointCloud& cloud,
                           double split_x) {
  std::size_t across = 0;
  for (const auto& [i, j] : bridges)
    across += (cloud.points[i].x < split_x) != (cloud.points[j].x < split_x) ? 1 : 0;
  return across;
}

detail::SliceBridges bridges_of(const PointCloud& cloud) {
  const detail::NearestNeighborLists lists = detail::find_nearest_neighbors(cloud, 12);
  const auto stack = detail::find_slice_stack(cloud, lists);
  if (!stack) return {};
  return detail::find_slice_bridges(cloud, lists, *stack);
}

TEST(FindSliceBridges, JoinEachContourOfATubeCutAcrossToTheNext) {
  const PointCloud cloud = planar_scan_of(test::cylinder(10.0, 1.0), 20000, {0, 0, 1});
  const detail::NearestNeighborLists lists = detail::find_nearest_neighbors(cloud, 12);
  const auto stack = detail::find_slice_stack(cloud, lists);
  ASSERT_TRUE(stack.has_value());
  const detail::SliceBridges bridges = detail::find_slice_bridges(cloud, lists, *stack);
  std::vector<int> bridged(cloud.size(), 0);
  for (const auto& [i, j] : bridges.between_planes) {
    ASSERT_LT(i, j);
    const auto step = static_cast<std::int64_t>(stack->slice_of[j]) - stack->slice_of[i];
    EXPECT_EQ(std::abs(step), 1);
    const bool on_the_tube = std::min(cloud.points[i].z, cloud.points[j].z) > 1.0 &&
                             std::max(cloud.points[i].z, cloud.points[j].z) < 9.0;
    if (on_the_tube) {
      EXPECT_LT(distance(cloud.points[i], cloud.points[j]), 1.5 * stack->spacing);
    }
    ++bridged[i];
    ++bridged[j];
  }
  std::size_t unbridged = 0;
  for (int b : bridged) unbridged += b == 0 ? 1 : 0;
  EXPECT_EQ(unbridged, 0u);
}

TEST(FindSliceBridges, NoneFromTheLastContourOfATubeToTheTubeBesideIt) {
  const PointCloud cloud = test::two_planar_tubes_side_by_side();
  const detail::SliceBridges bridges = bridges_of(cloud);
  EXPECT_FALSE(bridges.between_planes.empty());
  EXPECT_EQ(bridges_across(bridges.between_planes, cloud, 1.3), 0u);
  EXPECT_EQ(bridges_across(bridges.within_planes, cloud, 1.3), 0u);
}

TEST(FindSliceBridges, CloseTheUnsampledStripOverATubeCutLengthwise) {
  // Planes normal to x cut a tube along z lengthwise: each plane holds two lines, one on
  // each wall, and the outermost planes' lines face each other over a strip of surface that
  // no plane samples. Only a bridge within those planes closes the ring there.
  const PointCloud cloud = planar_scan_of(test::cylinder(10.0, 1.0), 20000, {1, 0, 0});
  const detail::SliceBridges bridges = bridges_of(cloud);
  std::size_t over_the_strip = 0;
  for (const auto& [i, j] : bridges.within_planes)
    over_the_strip += cloud.points[i].y * cloud.points[j].y < 0.0 ? 1 : 0;
  EXPECT_GT(over_the_strip, 100u);
}

TEST(FindSliceBridges, ExtractFollowsTubesCutAcrossObliquelyAndLengthwise) {
  struct Case {
    test::Centerline truth;
    Vec3 axis;
  };
  for (const Case& c :
       {Case{test::cylinder(10.0, 1.0), {1, 0, 0}}, Case{test::cylinder(10.0, 1.0), {1, 0, 1}},
        Case{test::half_torus(4.0, 1.0), {0, 1, 0}}}) {
    const PointCloud cloud = planar_scan_of(c.truth, 20000, c.axis);
    const Result result = extract_skeleton(cloud, Params{});
    const test::SkeletonScore score = test::score_skeleton(result.skeleton, c.truth);
    EXPECT_LT(score.mean_distance_r, 0.15) << format_score(score);
    EXPECT_GT(score.coverage, 0.97) << format_score(score);
    EXPECT_EQ(score.branch_nodes, 0u) << format_score(score);
    EXPECT_EQ(score.endpoints, 2u) << format_score(score);
  }
}

TEST(FindSliceBridges, ExtractKeepsADenseCTStackOfATreeToItsTopology) {
  // The benchmark tree's planar scan at 50,000 points: before the stack was recognised, its
  // planes cut the trunk into two halves lengthwise, and the skeleton had 16 branch nodes for
  // 8 and a mean distance of 0.39 r (0.087 r since).
  const test::Centerline truth = test::random_tree({});
  const PointCloud cloud = planar_scan_of(truth, 50000, {0, 1, 0});
  const Result result = extract_skeleton(cloud, Params{});
  const test::SkeletonScore score = test::score_skeleton(result.skeleton, truth);
  EXPECT_LT(score.mean_distance_r, 0.15) << format_score(score);
  EXPECT_GT(score.coverage, 0.97) << format_score(score);
  EXPECT_EQ(score.branch_nodes, score.truth_branch_nodes) << format_score(score);
}

TEST(FindSliceBridges, SameForOneAndTwoThreads) {
  const PointCloud cloud = planar_scan_of(test::random_tree({}), 20000, {0, 1, 0});
  Params one;
  one.threads = 1;
  Params two;
  two.threads = 2;
  const NeighborhoodGraph a = build_neighborhood_graph(cloud, 0, 10, 24, 3.0, true);
  EXPECT_FALSE(a.contour_gap.empty());
  const Result r1 = extract_skeleton(cloud, one);
  const Result r2 = extract_skeleton(cloud, two);
  EXPECT_EQ(r1.plane_count, a.plane_count);
  EXPECT_GT(r1.plane_count, 10u);
  EXPECT_EQ(r2.plane_count, r1.plane_count);
  ASSERT_EQ(r1.skeleton.nodes.size(), r2.skeleton.nodes.size());
  for (std::size_t k = 0; k < r1.skeleton.nodes.size(); ++k) {
    EXPECT_EQ(r1.skeleton.nodes[k].position.x, r2.skeleton.nodes[k].position.x);
    EXPECT_EQ(r1.skeleton.nodes[k].parent, r2.skeleton.nodes[k].parent);
  }
}

}  // namespace
}  // namespace geoskel
