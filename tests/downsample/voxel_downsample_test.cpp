// Voxel downsampling: what it keeps, that it is exact and deterministic, and that the skeleton
// of a sample twice as sparse as the cloud stays on the true centerline.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "geoskel/downsample.hpp"
#include "geoskel/error.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

constexpr double kPi = 3.14159265358979323846;

test::SyntheticShape y_shape() {
  test::SampleOptions options;
  options.point_count = 20000;
  return test::make_synthetic_shape("y", test::y_junction(6.0, 6.0, 35.0 * kPi / 180.0, 1.0),
                                    options);
}

/// The sampling distance sqrt(area / points), the area that of the Y's three tubes (radius 1,
/// 18 long in all) without their caps.
double sampling_distance(const PointCloud& cloud) {
  return std::sqrt(2.0 * kPi * 18.0 / static_cast<double>(cloud.size()));
}

TEST(VoxelDownsample, OnePointPerVoxelNearestItsCentroid) {
  PointCloud cloud;
  cloud.points = {{0.1, 0.1, 0.1}, {0.9, 0.9, 0.9}, {0.45, 0.5, 0.5}, {1.5, 0.2, 0.2}};
  const VoxelSample sample = voxel_downsample(cloud, 1.0);
  ASSERT_EQ(sample.cloud.size(), 2u);
  EXPECT_EQ(sample.kept, (std::vector<std::uint32_t>{2, 3}));  // centroid (0.48, 0.5, 0.5)
  EXPECT_EQ(sample.sample_of, (std::vector<std::uint32_t>{0, 0, 0, 1}));
}

TEST(VoxelDownsample, TiesGoToTheLowestIndex) {
  PointCloud cloud;
  cloud.points = {{0.2, 0.5, 0.5}, {0.8, 0.5, 0.5}};  // both 0.3 from the centroid
  EXPECT_EQ(voxel_downsample(cloud, 1.0).kept, (std::vector<std::uint32_t>{0}));
}

TEST(VoxelDownsample, SameKeptPointsWhateverTheInputOrder) {
  const test::SyntheticShape shape = y_shape();
  const VoxelSample forward = voxel_downsample(shape.cloud, 0.2);
  PointCloud reversed;
  reversed.points.assign(shape.cloud.points.rbegin(), shape.cloud.points.rend());
  const VoxelSample backward = voxel_downsample(reversed, 0.2);
  ASSERT_EQ(forward.cloud.size(), backward.cloud.size());
  std::vector<std::uint32_t> mapped;
  for (const std::uint32_t k : backward.kept)
    mapped.push_back(static_cast<std::uint32_t>(shape.cloud.size() - 1 - k));
  std::sort(mapped.begin(), mapped.end());
  EXPECT_EQ(mapped, forward.kept);
}

TEST(VoxelDownsample, AThirdOfTheSpacingKeepsNearlyEveryPoint) {
  const test::SyntheticShape shape = y_shape();
  const double spacing = sampling_distance(shape.cloud);
  const VoxelSample sample = voxel_downsample(shape.cloud, spacing / 3.0);
  std::printf("voxel %.4f (spacing / 3) keeps %zu of %zu points\n", spacing / 3.0,
              sample.cloud.size(), shape.cloud.size());
  EXPECT_GT(sample.cloud.size(), 0.95 * static_cast<double>(shape.cloud.size()));
}

TEST(VoxelDownsample, TwiceTheSpacingKeepsTheSkeletonOnTheCenterline) {
  const test::SyntheticShape shape = y_shape();
  const double spacing = sampling_distance(shape.cloud);
  const VoxelSample sample = voxel_downsample(shape.cloud, 2.0 * spacing);
  std::printf("voxel %.4f (2 x spacing) keeps %zu of %zu points\n", 2.0 * spacing,
              sample.cloud.size(), shape.cloud.size());
  EXPECT_LT(sample.cloud.size(), shape.cloud.size() / 2);
  const Result result = extract_skeleton(sample.cloud);
  const test::SkeletonScore score = test::score_skeleton(result.skeleton, shape.truth);
  SCOPED_TRACE(test::format_score(score));
  EXPECT_LT(score.mean_distance_r, 0.2);
  EXPECT_GT(score.coverage, 0.9);
  EXPECT_EQ(score.branch_nodes, 1u);

  // Every input point gets the node of its voxel's kept point.
  const PointLabels labels = labels_for_input(result.labels, sample);
  ASSERT_EQ(labels.node.size(), shape.cloud.size());
  for (std::size_t i = 0; i < shape.cloud.size(); ++i)
    ASSERT_EQ(labels.node[i], result.labels.node[sample.sample_of[i]]);
}

TEST(VoxelDownsample, RefusesANonPositiveSize) {
  PointCloud cloud;
  cloud.points = {{0, 0, 0}, {1, 1, 1}};
  EXPECT_THROW(voxel_downsample(cloud, 0.0), Error);
  EXPECT_THROW(voxel_downsample(cloud, -1.0), Error);
  EXPECT_THROW(voxel_downsample(cloud, 1e-300), Error);
}

}  // namespace
}  // namespace geoskel
