// Tests for the fit score: distances to the tube surface in local radii, with no ground truth,
// ranking skeletons the way the ground-truth metrics do.

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "geoskel/error.hpp"
#include "geoskel/evaluate.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "geoskel/fit_score.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

constexpr double pi = std::numbers::pi;

PointCloud sampled(const test::Centerline& truth, std::size_t points, double noise = 0.0) {
  test::SampleOptions options;
  options.point_count = points;
  options.noise = noise;
  return test::sample_tube_surface(truth, options);
}

Skeleton shifted(Skeleton skeleton, Vec3 by) {
  for (SkeletonNode& node : skeleton.nodes) node.position += by;
  return skeleton;
}

/// The skeleton without the nodes for which `drop` holds (their children re-parented to -1
/// would split it; `drop` must only remove whole subtrees at the end of the list).
template <class Drop>
Skeleton without(const Skeleton& skeleton, Drop drop) {
  Skeleton out;
  std::vector<std::int32_t> index(skeleton.size(), -1);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (drop(skeleton.nodes[i])) continue;
    SkeletonNode node = skeleton.nodes[i];
    node.parent = node.parent < 0 ? -1 : index[static_cast<std::size_t>(node.parent)];
    index[i] = static_cast<std::int32_t>(out.nodes.size());
    out.nodes.push_back(node);
  }
  return out;
}

TEST(FitDistances, SignedInLocalRadii) {
  Skeleton s;
  s.nodes.push_back({{0, 0, 0}, 2.0, -1, 0, 0});
  s.nodes.push_back({{0, 0, 10}, 1.0, 0, 1, 0});
  PointCloud cloud;
  cloud.points = {{0, 0, 5}, {1.5, 0, 5}, {2.25, 0, 5}, {0, 0, 11.5}, {0, 0, -3}, {0, 0, 1e9}};
  const std::vector<double> d = fit_distances(cloud, s);
  ASSERT_EQ(d.size(), cloud.size());
  EXPECT_NEAR(d[0], -1.0, 1e-12);           // on the axis
  EXPECT_NEAR(d[1], 0.0, 1e-12);            // r = 1.5 at mid-height
  EXPECT_NEAR(d[2], 0.5, 1e-12);            // half a radius outside
  EXPECT_NEAR(d[3], 0.5, 1e-12);            // beyond the tip: the tip's ball
  EXPECT_NEAR(d[4], 0.5, 1e-12);            // below the root's ball of radius 2
  EXPECT_NEAR(d[5], (1e9 - 10 - 1), 1e-3);  // far away, still exact
}

TEST(FitDistances, PointsInsideAThickTrunkBesideATwigFitTheTrunk) {
  // Near the twig's root the twig's axis is the nearest axis, but the point lies on the
  // trunk's surface: the union's distance, not the nearest axis's, is what counts.
  const test::Centerline truth = test::trunk_with_twig(12.0, 1.5, 5.0, 0.3);
  const FitScore fit = fit_score(sampled(truth, 20000), test::to_skeleton(truth));
  EXPECT_LT(fit.median_r, 0.01);
  EXPECT_LT(fit.p95_r, 0.02);
  EXPECT_EQ(fit.far_share, 0.0);
}

TEST(FitDistances, TrueSkeletonScoresNoiseLevel) {
  const test::Centerline truth = test::y_junction(6.0, 6.0, 35.0 * pi / 180.0, 1.0);
  const FitScore clean = fit_score(sampled(truth, 20000), test::to_skeleton(truth));
  EXPECT_LT(clean.median_r, 0.01);
  EXPECT_LT(clean.p95_r, 0.02);
  EXPECT_EQ(clean.far_share, 0.0);
  EXPECT_EQ(clean.point_count, 20000u);
  // Gaussian noise of 5 % r along the normal: median |N(0, 0.05)| = 0.034.
  const FitScore noisy = fit_score(sampled(truth, 20000, 0.05), test::to_skeleton(truth));
  EXPECT_NEAR(noisy.median_r, 0.034, 0.006);
  EXPECT_NEAR(noisy.p95_r, 0.098, 0.015);
  EXPECT_LT(noisy.far_share, 0.001);
}

TEST(FitDistances, RanksSkeletonsLikeTheGroundTruth) {
  const test::Centerline truth = test::y_junction(6.0, 6.0, 35.0 * pi / 180.0, 1.0);
  const PointCloud cloud = sampled(truth, 20000);
  const Skeleton exact = test::to_skeleton(truth);
  const Skeleton quarter = shifted(exact, {0.25, 0, 0});
  const Skeleton half = shifted(exact, {0.5, 0, 0});
  // The +x arm removed (its nodes come after the stem and the other arm's branch point).
  const Skeleton truncated = without(
      exact, [](const SkeletonNode& n) { return n.position.x > 0.5 && n.position.z > 6.0; });
  ASSERT_LT(truncated.size(), exact.size());

  const FitScore fit_exact = fit_score(cloud, exact);
  const FitScore fit_quarter = fit_score(cloud, quarter);
  const FitScore fit_half = fit_score(cloud, half);
  const FitScore fit_truncated = fit_score(cloud, truncated);
  const SkeletonScore truth_quarter = test::score_skeleton(quarter, truth);
  const SkeletonScore truth_half = test::score_skeleton(half, truth);
  const SkeletonScore truth_truncated = test::score_skeleton(truncated, truth);

  // Shifts: both rank exact < 0.25 r < 0.5 r.
  EXPECT_LT(test::score_skeleton(exact, truth).mean_distance_r, truth_quarter.mean_distance_r);
  EXPECT_LT(truth_quarter.mean_distance_r, truth_half.mean_distance_r);
  EXPECT_LT(fit_exact.median_r, fit_quarter.median_r);
  EXPECT_LT(fit_quarter.median_r, fit_half.median_r);
  EXPECT_GT(fit_half.median_r, 0.2);
  EXPECT_GT(fit_half.p95_r, 0.4);
  // A missing branch: the ground truth loses coverage, the fit finds unexplained points.
  EXPECT_LT(truth_truncated.coverage, 0.8);
  EXPECT_GT(fit_truncated.far_share, 0.15);
  EXPECT_GT(fit_truncated.far_share, 10 * fit_exact.far_share + 0.1);
  EXPECT_GT(fit_truncated.p95_r, 1.0);
}

TEST(FitDistances, ExtractedSkeletonFitsAndLabelsEveryPoint) {
  const PointCloud cloud = sampled(test::cylinder(10.0, 1.0), 8000);
  const Result result = extract_skeleton(cloud, Params{});
  ASSERT_TRUE(result.has_fit);
  EXPECT_EQ(result.labels.fit_distance.size(), cloud.size());
  EXPECT_LT(result.fit.median_r, 0.1);
  EXPECT_LT(result.fit.far_share, 0.1);
  Params off;
  off.compute_fit = false;
  const Result skipped = extract_skeleton(cloud, off);
  EXPECT_FALSE(skipped.has_fit);
  EXPECT_TRUE(skipped.labels.fit_distance.empty());
}

TEST(FitDistances, SameResultOnAnyThreadCount) {
  const test::Centerline truth = test::random_tree({});
  const PointCloud cloud = sampled(truth, 20000, 0.05);
  const Skeleton skeleton = shifted(test::to_skeleton(truth), {0.1, 0.2, 0});
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<double> one = fit_distances(cloud, skeleton);
  omp_set_num_threads(std::max(2, saved));
  const std::vector<double> many = fit_distances(cloud, skeleton);
  omp_set_num_threads(saved);
  EXPECT_EQ(one, many);
}

/// min over every frustum of d - r(t), divided by that frustum's r(t): the definition, by brute
/// force.
std::vector<double> brute_force_fit(const PointCloud& cloud, const Skeleton& skeleton) {
  std::vector<double> out;
  for (const Vec3 p : cloud.points) {
    double best = std::numeric_limits<double>::infinity();
    double best_radius = 1.0;
    for (const SkeletonNode& node : skeleton.nodes) {
      if (node.parent < 0) continue;
      const SkeletonNode& parent = skeleton.nodes[static_cast<std::size_t>(node.parent)];
      const Vec3 axis = node.position - parent.position;
      const double t = std::clamp(dot(p - parent.position, axis) / dot(axis, axis), 0.0, 1.0);
      const double radius = parent.radius + (node.radius - parent.radius) * t;
      const double d = distance(p, parent.position + axis * t) - radius;
      if (d < best) {
        best = d;
        best_radius = radius;
      }
    }
    out.push_back(best / best_radius);
  }
  return out;
}

TEST(FitDistances, PrunedSearchMatchesBruteForceWithAndWithoutHint) {
  // An extracted skeleton (noisy node positions and radii, thousands of short segments in
  // chains and branch nodes) and points on, inside, beside and far from its tubes.
  const test::Centerline truth = test::random_tree({});
  const PointCloud cloud = sampled(truth, 30000, 0.05);
  const Result result = extract_skeleton(cloud, Params{});
  ASSERT_GT(result.skeleton.size(), 100u);
  PointCloud queries = cloud;
  std::vector<std::int32_t> hint = result.labels.node;
  for (std::size_t i = 0; i < cloud.size(); i += 7) {
    const Vec3 p = cloud.points[i];
    queries.points.push_back(p * 1.1 + Vec3{0.3, -0.2, 0.5});
    queries.points.push_back(p * 3.0);
    hint.push_back(hint[i]);  // a misleading hint must not change the answer
    hint.push_back(-1);
  }
  const std::vector<double> expected = brute_force_fit(queries, result.skeleton);
  const std::vector<double> plain = fit_distances(queries, result.skeleton);
  const std::vector<double> hinted = fit_distances(queries, result.skeleton, hint);
  ASSERT_EQ(plain.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_NEAR(plain[i], expected[i], 1e-9 * std::max(1.0, std::abs(expected[i]))) << i;
    ASSERT_EQ(hinted[i], plain[i]) << i;
  }
  EXPECT_EQ(result.labels.fit_distance, fit_distances(cloud, result.skeleton, result.labels.node));
  try {
    fit_distances(queries, result.skeleton, std::span<const std::int32_t>(hint).first(3));
    ADD_FAILURE() << "a hint of the wrong length was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadParams);
  }
}

TEST(FitDistances, LoneNodesAreBallsAndBadInputIsRefused) {
  Skeleton ball;
  ball.nodes.push_back({{0, 0, 0}, 2.0, -1, 0, 0});
  PointCloud cloud;
  cloud.points = {{0, 0, 3}, {std::nan(""), 0, 0}};
  const std::vector<double> d = fit_distances(cloud, ball);
  EXPECT_NEAR(d[0], 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(d[1]));
  try {
    fit_distances(cloud, Skeleton{});
    ADD_FAILURE() << "empty skeleton accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadGeometry);
  }
  ball.nodes[0].radius = 0.0;
  try {
    fit_distances(cloud, ball);
    ADD_FAILURE() << "skeleton without radii accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadGeometry);
  }
}

TEST(FitDistances, RoundingLevelRadiiDoNotBlowUpTheGrid) {
  // Collinear points give radii of 1e-10 over a skeleton 2 long: cut into cells of the radius,
  // the grid would hold 10^9 pieces.
  Skeleton line;
  PointCloud cloud;
  for (int i = 0; i < 60; ++i) {
    line.nodes.push_back({{0.03 * i, 0, 0}, 1e-10 * (1 + i % 3), i - 1, i, 0});
    if (i + 1 < 60) cloud.points.push_back({0.03 * i + 0.01, 0, 0});
  }
  const std::vector<double> d = fit_distances(cloud, line);
  for (const double v : d) EXPECT_LT(v, 0.0);  // on the axis: inside
}

TEST(SummarizeFit, MedianPercentileAndFarShare) {
  std::vector<double> d;
  for (int i = 0; i <= 100; ++i) d.push_back((i % 2 == 0 ? -1 : 1) * i / 100.0);
  d.push_back(std::nan(""));
  const FitScore s = summarize_fit(d);
  EXPECT_EQ(s.point_count, 101u);
  EXPECT_DOUBLE_EQ(s.median_r, 0.5);
  EXPECT_DOUBLE_EQ(s.p95_r, 0.95);
  EXPECT_DOUBLE_EQ(s.far_share, 50.0 / 101.0);
  const FitScore none = summarize_fit(std::vector<double>{});
  EXPECT_TRUE(std::isnan(none.median_r));
  EXPECT_EQ(none.far_share, 0.0);
}

}  // namespace
}  // namespace geoskel
