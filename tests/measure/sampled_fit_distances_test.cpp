// Tests for the fit scored on a strided sample of the points.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "geoskel/extract_skeleton.hpp"
#include "geoskel/fit_score.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

struct Scene {
  PointCloud cloud;
  Skeleton skeleton;
};

Scene noisy_tree(std::size_t points) {
  const test::Centerline truth = test::random_tree({});
  test::SampleOptions options;
  options.point_count = points;
  options.noise = 0.05;
  Scene scene;
  scene.cloud = test::sample_tube_surface(truth, options);
  scene.skeleton = test::to_skeleton(truth);
  return scene;
}

TEST(SampledFitDistances, EveryPointWhenTheLimitIsZeroOrAtLeastTheSize) {
  const Scene scene = noisy_tree(3000);
  const std::vector<double> all = fit_distances(scene.cloud, scene.skeleton);
  EXPECT_EQ(sampled_fit_distances(scene.cloud, scene.skeleton, {}, 0), all);
  EXPECT_EQ(sampled_fit_distances(scene.cloud, scene.skeleton, {}, 3000), all);
}

TEST(SampledFitDistances, ScoresTheSampleExactlyAndLeavesTheOthersNaN) {
  const Scene scene = noisy_tree(3001);
  const std::vector<double> all = fit_distances(scene.cloud, scene.skeleton);
  // ceil(3001 / 1000) = 4: about one point in four.
  const std::vector<double> sampled = sampled_fit_distances(scene.cloud, scene.skeleton, {}, 1000);
  ASSERT_EQ(sampled.size(), all.size());
  std::size_t scored = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (in_fit_sample(i, 4)) {
      EXPECT_EQ(sampled[i], all[i]) << i;
      ++scored;
    } else {
      EXPECT_TRUE(std::isnan(sampled[i])) << i;
    }
  }
  EXPECT_NEAR(static_cast<double>(scored), 750.0, 75.0);
}

TEST(SampledFitDistances, TheSampleIsNotAStrideOfTheFileOrder) {
  // A file of scan lines 8 points long: every 4th point would sit in two columns only.
  std::size_t column_counts[8] = {};
  for (std::size_t i = 0; i < 8000; ++i) {
    if (in_fit_sample(i, 4)) ++column_counts[i % 8];
  }
  for (std::size_t count : column_counts) EXPECT_NEAR(static_cast<double>(count), 250.0, 60.0);
  EXPECT_TRUE(in_fit_sample(12345, 1));
  EXPECT_TRUE(in_fit_sample(12345, 0));
}

TEST(SampledFitDistances, SummaryOfTheSampleIsCloseToThatOfAllPoints) {
  const Scene scene = noisy_tree(60000);
  const FitScore all = summarize_fit(fit_distances(scene.cloud, scene.skeleton));
  const FitScore sample =
      summarize_fit(sampled_fit_distances(scene.cloud, scene.skeleton, {}, 20000));
  EXPECT_NEAR(static_cast<double>(sample.point_count), 20000.0, 1000.0);
  EXPECT_NEAR(sample.median_r, all.median_r, 0.05 * all.median_r);
  EXPECT_NEAR(sample.p95_r, all.p95_r, 0.05 * all.p95_r);
}

TEST(SampledFitDistances, NearNodeHintsAreSampledWithTheirPoints) {
  const Scene scene = noisy_tree(4000);
  Params params;
  params.compute_fit = false;
  const Result result = extract_skeleton(scene.cloud, params);
  const std::vector<double> hinted =
      sampled_fit_distances(scene.cloud, result.skeleton, result.labels.node, 1000);
  const std::vector<double> plain = sampled_fit_distances(scene.cloud, result.skeleton, {}, 1000);
  ASSERT_EQ(hinted.size(), plain.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    if (std::isnan(plain[i])) {
      EXPECT_TRUE(std::isnan(hinted[i]));
    } else {
      EXPECT_EQ(hinted[i], plain[i]) << i;
    }
  }
  const std::vector<std::int32_t> too_short(10, 0);
  EXPECT_ANY_THROW(sampled_fit_distances(scene.cloud, result.skeleton, too_short, 1000));
}

TEST(SampledFitDistances, PipelineScoresAtMostTheLimit) {
  const Scene scene = noisy_tree(6000);
  Params params;
  params.fit_point_limit = 2000;
  const Result result = extract_skeleton(scene.cloud, params);
  ASSERT_TRUE(result.has_fit);
  EXPECT_NEAR(static_cast<double>(result.fit.point_count), 2000.0, 200.0);
  params.fit_point_limit = 0;
  EXPECT_EQ(extract_skeleton(scene.cloud, params).fit.point_count, scene.cloud.size());
}

}  // namespace
}  // namespace geoskel
