#include "geoskel/smooth_skeleton.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geoskel/branches.hpp"
#include "geoskel/error.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

/// The true centerline as a skeleton resampled every `step`, each node moved by Gaussian noise
/// of sigma `noise` x its radius: centroids as the level sets give them.
Skeleton noisy_nodes_along(const test::Centerline& truth, double step, double noise,
                           std::uint64_t seed) {
  Skeleton dense = test::to_skeleton(truth);
  smooth_skeleton(dense, step);  // a spline through exact points is the curve itself
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const std::vector<std::uint32_t> children = child_counts(dense);
  for (std::size_t i = 0; i < dense.size(); ++i) {
    SkeletonNode& node = dense.nodes[i];
    const bool end = node.parent < 0 || children[i] != 1;  // tips and branch nodes stay put
    if (end) continue;
    const double sigma = noise * node.radius;
    node.position = node.position + Vec3{gauss(random), gauss(random), gauss(random)} * sigma;
  }
  return dense;
}

TEST(SmoothSkeleton, RemovesCentroidScatterOnAHelix) {
  const test::Centerline truth = test::helix(3.0, 4.0, 2.0, 0.6);
  const Skeleton noisy = noisy_nodes_along(truth, 0.15, 0.25, 3);
  Skeleton smoothed = noisy;
  smooth_skeleton(smoothed, 0.15);
  const double before = test::score_skeleton(noisy, truth).mean_distance_r;
  const double after = test::score_skeleton(smoothed, truth).mean_distance_r;
  EXPECT_GT(before, 0.2);
  EXPECT_LT(after, 0.7 * before);
  // A bend is a bend, not noise: the helix keeps its length within a few percent.
  const test::SkeletonScore score = test::score_skeleton(smoothed, truth);
  EXPECT_GT(score.coverage, 0.98);
}

TEST(SmoothSkeleton, KeepsTopologyAndBranchNodePositions) {
  const test::Centerline truth = test::random_tree({});
  const Skeleton noisy = noisy_nodes_along(truth, 0.2, 0.2, 5);
  Skeleton smoothed = noisy;
  const std::vector<std::int32_t> map = smooth_skeleton(smoothed, 0.3);
  EXPECT_EQ(count_branch_nodes(smoothed), count_branch_nodes(noisy));
  EXPECT_EQ(count_endpoints(smoothed), count_endpoints(noisy));
  EXPECT_EQ(split_into_branches(smoothed).size(), split_into_branches(noisy).size());
  ASSERT_EQ(map.size(), noisy.size());
  const std::vector<std::uint32_t> children = child_counts(noisy);
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    ASSERT_GE(map[i], 0);
    ASSERT_LT(map[i], static_cast<std::int32_t>(smoothed.size()));
    if (children[i] >= 2 || children[i] == 0) {
      const Vec3 moved = smoothed.nodes[static_cast<std::size_t>(map[i])].position;
      EXPECT_EQ(distance(moved, noisy.nodes[i].position), 0.0) << "node " << i;
    }
  }
  for (std::size_t i = 0; i < smoothed.size(); ++i)
    EXPECT_LT(smoothed.nodes[i].parent, static_cast<std::int32_t>(i));
}

TEST(SmoothSkeleton, ResamplesAtTheGivenSpacing) {
  const test::Centerline truth = test::cylinder(10.0, 1.0);
  Skeleton skeleton = noisy_nodes_along(truth, 0.37, 0.1, 9);
  smooth_skeleton(skeleton, 0.5);
  ASSERT_EQ(skeleton.size(), 21u);  // 10 / 0.5 segments
  for (std::size_t i = 1; i < skeleton.size(); ++i) {
    const double step =
        distance(skeleton.nodes[i].position,
                 skeleton.nodes[static_cast<std::size_t>(skeleton.nodes[i].parent)].position);
    EXPECT_NEAR(step, 0.5, 0.1);
    EXPECT_NEAR(skeleton.nodes[i].radius, 1.0, 0.05);
  }
}

TEST(SmoothSkeleton, ShortBranchesAndLoneNodesSurvive) {
  Skeleton skeleton;
  skeleton.nodes.push_back({{0, 0, 0}, 1.0, -1, 0, 0});
  skeleton.nodes.push_back({{1, 0, 0}, 1.0, 0, 1, 0});
  skeleton.nodes.push_back({{5, 5, 5}, 0.5, -1, 0, 1});
  const std::vector<std::int32_t> map = smooth_skeleton(skeleton, 0.25);
  EXPECT_EQ(skeleton.size(), 5u + 1u);
  EXPECT_EQ(map[2], 5);
  EXPECT_EQ(skeleton.nodes[5].component, 1u);
}

TEST(SmoothSkeleton, RefusesABadSpacing) {
  Skeleton skeleton;
  EXPECT_THROW(smooth_skeleton(skeleton, 0.0), Error);
  EXPECT_THROW(smooth_skeleton(skeleton, std::nan("")), Error);
}

TEST(SmoothSkeleton, ExtractWithSmoothingStaysOnTheAxisOfANoisyY) {
  const test::Centerline truth = test::y_junction(6, 6, 35.0 * M_PI / 180.0, 1.0);
  test::SampleOptions sample;
  sample.noise = 0.05;
  const PointCloud cloud = test::sample_tube_surface(truth, sample);
  Params params;
  const Result plain = extract_skeleton(cloud, params);
  params.smooth_spacing = 0.25;
  const Result smooth = extract_skeleton(cloud, params);
  const test::SkeletonScore before = test::score_skeleton(plain.skeleton, truth);
  const test::SkeletonScore after = test::score_skeleton(smooth.skeleton, truth);
  // Within a hundredth of a radius of the unsmoothed skeleton (0.043 -> 0.045 r): a
  // share of it would be brittle now that the skeleton without smoothing sits this close.
  EXPECT_LE(after.mean_distance_r, before.mean_distance_r + 0.01);
  EXPECT_EQ(after.branch_nodes, before.branch_nodes);
  EXPECT_EQ(after.endpoints, before.endpoints);
  for (const std::int32_t node : smooth.labels.node)
    EXPECT_LT(node, static_cast<std::int32_t>(smooth.skeleton.size()));
}

TEST(SmoothSkeleton, ExtractWithSmoothingKeepsTheAxisOfATubeSeenFromOneSide) {
  // The nodes move onto the axes of their arcs before the branches are smoothed; smoothing
  // the barycenters of the half rings instead left the skeleton 0.17 r off the axis.
  test::SampleOptions sample;
  sample.point_count = 20000;
  sample.view_direction = {1.0, 0.3, 0.2};
  const test::Centerline truth = test::cylinder(10.0, 1.0);
  const PointCloud cloud = test::sample_tube_surface(truth, sample);
  Params params;
  params.smooth_spacing = 0.25;
  const test::SkeletonScore score =
      test::score_skeleton(extract_skeleton(cloud, params).skeleton, truth);
  EXPECT_LT(score.mean_distance_r, 0.05) << test::format_score(score);
  EXPECT_EQ(score.endpoints, 2u);
}

}  // namespace
}  // namespace geoskel
