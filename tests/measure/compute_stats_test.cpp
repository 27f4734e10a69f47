// Tests for compute_stats on shapes with known figures: a cylinder's volume and area, a Y's
// angles, a helix's tortuosity, Murray's law on a constructed junction.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geoskel/extract_skeleton.hpp"
#include "geoskel/stats.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

constexpr double pi = std::numbers::pi;

SkeletonNode node(Vec3 p, double r, std::int32_t parent) { return {p, r, parent, 0, 0}; }

TEST(ComputeStats, CylinderLengthAreaAndVolume) {
  const SkeletonStats s = compute_stats(test::to_skeleton(test::cylinder(10.0, 1.0)));
  EXPECT_NEAR(s.total_length, 10.0, 1e-9);
  EXPECT_NEAR(s.volume, pi * 10.0, 1e-9);
  EXPECT_NEAR(s.surface_area, 2.0 * pi * 10.0, 1e-9);
  EXPECT_EQ(s.branch_count, 1u);
  EXPECT_EQ(s.branch_node_count, 0u);
  EXPECT_EQ(s.tip_count, 1u);
  EXPECT_EQ(s.max_order, 0u);
  EXPECT_EQ(s.max_strahler_order, 1u);
  ASSERT_EQ(s.branches.size(), 1u);
  EXPECT_NEAR(s.branches[0].tortuosity, 1.0, 1e-12);
  EXPECT_NEAR(s.branches[0].mean_radius, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(s.branches[0].angle_to_parent_deg));
}

TEST(ComputeStats, ConeFrustumIsExact) {
  Skeleton cone;
  cone.nodes = {node({0, 0, 0}, 2.0, -1), node({0, 0, 3}, 1.0, 0)};
  const SkeletonStats s = compute_stats(cone);
  EXPECT_NEAR(s.volume, pi * 3.0 * (4.0 + 2.0 + 1.0) / 3.0, 1e-12);
  EXPECT_NEAR(s.surface_area, pi * 3.0 * std::sqrt(9.0 + 1.0), 1e-12);
  EXPECT_NEAR(s.branches[0].mean_radius, 1.5, 1e-12);
  EXPECT_EQ(s.branches[0].start_radius, 2.0);
  EXPECT_EQ(s.branches[0].end_radius, 1.0);
}

TEST(ComputeStats, ExtractedCylinderVolumeWithinAFewPercent) {
  // The cloud's tube is 10 long with caps; the skeleton stops short of the caps, so compare
  // the volume with that of a unit-radius cylinder of the skeleton's own length.
  test::SampleOptions options;
  options.point_count = 10000;
  const Result result =
      extract_skeleton(test::sample_tube_surface(test::cylinder(10.0, 1.0), options), Params{});
  const SkeletonStats s = compute_stats(result.skeleton);
  EXPECT_EQ(s.branch_count, 1u);
  EXPECT_GT(s.total_length, 8.0);
  EXPECT_NEAR(s.volume, pi * s.total_length, 0.05 * pi * s.total_length);
  EXPECT_NEAR(s.surface_area, 2.0 * pi * s.total_length, 0.05 * 2.0 * pi * s.total_length);
}

TEST(ComputeStats, YJunctionAngles) {
  const double half = 35.0;
  const SkeletonStats s =
      compute_stats(test::to_skeleton(test::y_junction(6.0, 6.0, half * pi / 180.0, 1.0)));
  ASSERT_EQ(s.branch_count, 3u);
  EXPECT_EQ(s.branch_node_count, 1u);
  EXPECT_EQ(s.tip_count, 2u);
  EXPECT_EQ(s.max_order, 1u);
  EXPECT_EQ(s.max_strahler_order, 2u);
  EXPECT_EQ(s.branches[0].strahler_order, 2u);
  EXPECT_NEAR(s.branches[1].angle_to_parent_deg, half, 0.1);
  EXPECT_NEAR(s.branches[2].angle_to_parent_deg, half, 0.1);
  ASSERT_EQ(s.branch_nodes.size(), 1u);
  const BranchNodeStats& junction = s.branch_nodes[0];
  EXPECT_EQ(junction.parent_branch, 0);
  ASSERT_EQ(junction.pair_angles_deg.size(), 3u);  // stem-arm, stem-arm, arm-arm
  EXPECT_NEAR(junction.pair_angles_deg[0], 180.0 - half, 0.1);
  EXPECT_NEAR(junction.pair_angles_deg[1], 180.0 - half, 0.1);
  EXPECT_NEAR(junction.pair_angles_deg[2], 2.0 * half, 0.1);
  // Equal radii: no positive Murray exponent exists.
  EXPECT_TRUE(std::isnan(junction.murray_exponent));
  EXPECT_NEAR(junction.radius_ratios[0], 1.0, 1e-12);
}

TEST(ComputeStats, ExtractedYAnglesWithinAFewDegrees) {
  test::SampleOptions options;
  options.point_count = 20000;
  const test::Centerline truth = test::y_junction(6.0, 6.0, 35.0 * pi / 180.0, 1.0);
  Params params;
  params.source = parse_source("lowest-z");
  const Result result = extract_skeleton(test::sample_tube_surface(truth, options), params);
  const SkeletonStats s = compute_stats(result.skeleton);
  ASSERT_EQ(s.branch_nodes.size(), 1u);
  ASSERT_EQ(s.branch_nodes[0].pair_angles_deg.size(), 3u);
  EXPECT_NEAR(s.branch_nodes[0].pair_angles_deg[2], 70.0, 8.0);
  for (const BranchStats& b : s.branches) {
    if (b.parent >= 0) {
      EXPECT_NEAR(b.angle_to_parent_deg, 35.0, 8.0);
    }
  }
}

TEST(ComputeStats, HelixTortuosity) {
  const double radius = 3.0;
  const double pitch = 4.0;
  const double turns = 2.0;
  const SkeletonStats s = compute_stats(test::to_skeleton(test::helix(radius, pitch, turns, 0.6)));
  ASSERT_EQ(s.branches.size(), 1u);
  const double length = turns * std::hypot(2.0 * pi * radius, pitch);
  const double chord = turns * pitch;  // whole turns end above the start
  EXPECT_NEAR(s.branches[0].length, length, 0.002 * length);
  EXPECT_NEAR(s.branches[0].chord_length, chord, 1e-9);
  EXPECT_NEAR(s.branches[0].tortuosity, length / chord, 0.002 * length / chord);
}

/// A parent of radius 1 along +z meeting two children of radii r1, r2 at (0, 0, 5).
Skeleton junction(double r1, double r2) {
  Skeleton s;
  for (int i = 0; i <= 10; ++i) s.nodes.push_back(node({0, 0, 0.5 * i}, 1.0, i - 1));
  for (const auto& [r, side] : {std::pair{r1, 1.0}, std::pair{r2, -1.0}}) {
    std::int32_t parent = 10;
    for (int i = 1; i <= 10; ++i) {
      s.nodes.push_back(node({side * 0.3 * i, 0, 5 + 0.4 * i}, r, parent));
      parent = static_cast<std::int32_t>(s.nodes.size() - 1);
    }
  }
  return s;
}

TEST(ComputeStats, MurrayExponentOfAConstructedJunction) {
  const double r1 = 0.8;
  const double r2 = std::cbrt(1.0 - r1 * r1 * r1);
  const SkeletonStats s = compute_stats(junction(r1, r2));
  ASSERT_EQ(s.branch_nodes.size(), 1u);
  EXPECT_NEAR(s.branch_nodes[0].parent_radius, 1.0, 1e-12);
  EXPECT_NEAR(s.branch_nodes[0].child_radii[0], r1, 1e-12);
  EXPECT_NEAR(s.branch_nodes[0].murray_exponent, 3.0, 1e-6);
  EXPECT_NEAR(s.branch_nodes[0].radius_ratios[1], 1.0 / r2, 1e-12);
  // Children 0.3 x 5 / 0.4 x 5 = 36.87 degrees off the parent's axis, 73.74 apart.
  EXPECT_NEAR(s.branches[1].angle_to_parent_deg, std::atan2(0.3, 0.4) * 180 / pi, 1e-9);
}

TEST(MurrayExponent, SolvesAndRefuses) {
  EXPECT_NEAR(murray_exponent(1.0, {std::sqrt(0.5), std::sqrt(0.5)}), 2.0, 1e-8);
  EXPECT_NEAR(murray_exponent(2.0, {1.0, 1.0}), 1.0, 1e-8);
  EXPECT_NEAR(murray_exponent(1.0, {0.5, 0.5, 0.5}), std::log(3.0) / std::log(2.0), 1e-8);
  EXPECT_TRUE(std::isnan(murray_exponent(1.0, {1.0, 0.5})));
  EXPECT_TRUE(std::isnan(murray_exponent(1.0, {0.5})));
  EXPECT_TRUE(std::isnan(murray_exponent(0.0, {0.5, 0.5})));
  EXPECT_TRUE(std::isnan(murray_exponent(1.0, {0.5, 0.0})));
}

TEST(ComputeStats, RootWithThreeChildrenAndRootThroughBranches) {
  Skeleton star;
  star.nodes = {node({0, 0, 0}, 1, -1), node({1, 0, 0}, 1, 0), node({0, 1, 0}, 1, 0),
                node({0, 0, 1}, 1, 0)};
  SkeletonStats s = compute_stats(star);
  ASSERT_EQ(s.branch_nodes.size(), 1u);
  EXPECT_EQ(s.branch_nodes[0].parent_branch, -1);
  EXPECT_EQ(s.branch_nodes[0].pair_angles_deg, (std::vector<double>{90, 90, 90}));
  EXPECT_TRUE(std::isnan(s.branch_nodes[0].murray_exponent));
  EXPECT_EQ(s.tip_count, 3u);
  // A root in the middle of a curve whose first side branches (see split_into_branches).
  Skeleton middle;
  middle.nodes = {node({0, 0, 0}, 1, -1), node({1, 0, 0}, 1, 0), node({2, 1, 0}, 1, 1),
                  node({2, -1, 0}, 1, 1), node({-1, 0, 0}, 1, 0)};
  s = compute_stats(middle);
  ASSERT_EQ(s.branch_nodes.size(), 1u);
  EXPECT_EQ(s.branch_nodes[0].node, 1u);
  EXPECT_EQ(s.branch_nodes[0].parent_branch, 0);
  EXPECT_EQ(s.branch_nodes[0].child_branches.size(), 2u);
  EXPECT_NEAR(s.branches[1].angle_to_parent_deg, 45.0, 1e-9);
  EXPECT_EQ(s.branch_node_count, 1u);
}

TEST(ComputeStats, EmptyAndJson) {
  const SkeletonStats empty = compute_stats(Skeleton{});
  EXPECT_EQ(empty.branch_count, 0u);
  EXPECT_EQ(empty.max_strahler_order, 0u);
  const std::string json =
      stats_json(compute_stats(test::to_skeleton(test::y_junction(6, 6, 0.6, 1))));
  for (const std::string key :
       {"{\"total_length\":", "\"branch_count\":3", "\"branch_node_count\":1", "\"tip_count\":2",
        "\"max_order\":1", "\"max_strahler_order\":2", "\"id\":0,\"parent\":-1",
        "\"angle_to_parent\":null", "\"id\":2,\"parent\":0", "\"murray_exponent\":null",
        "\"branch_nodes\":[\n{\"node_id\":"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  EXPECT_EQ(json.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace geoskel
