#include "support/centerline_metrics.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "support/synthetic_shapes.hpp"

namespace geoskel::test {
namespace {

constexpr double pi = std::numbers::pi;

Skeleton skeleton_of(const Centerline& c, Vec3 shift = {}, double radius_scale = 1.0) {
  Skeleton s;
  for (const auto& node : c.nodes) {
    SkeletonNode n;
    n.position = node.position + shift;
    n.radius = node.radius * radius_scale;
    n.parent = node.parent;
    s.nodes.push_back(n);
  }
  return s;
}

/// Appends `count` nodes evenly spaced on the segment from a to b. With parent < 0 the first
/// node is a new root at a and the last lies at b; otherwise the chain hangs from `parent`
/// (which sits at a) and its nodes run from one step past a to b.
void append_chain(Skeleton& s, int parent, Vec3 a, Vec3 b, int count, double radius = 1.0) {
  const bool new_root = parent < 0;
  const int steps = new_root ? count - 1 : count;
  for (int k = new_root ? 0 : 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    s.nodes.push_back({lerp(a, b, t), radius, parent, -1, 0});
    parent = static_cast<int>(s.nodes.size()) - 1;
  }
}

TEST(CenterlineMetrics, TruthAgainstItselfIsPerfect) {
  const std::vector<Centerline> truths{cylinder(10, 1),      half_torus(4, 1),
                                       helix(3, 4, 2, 0.6),  y_junction(6, 6, 35 * pi / 180, 1),
                                       t_junction(12, 6, 1), star(5, 6, 1),
                                       u_shape(1, 1, 8),     random_tree({})};
  for (const auto& truth : truths) {
    const SkeletonScore s = score_skeleton(skeleton_of(truth), truth);
    EXPECT_LT(s.mean_distance_r, 1e-9) << format_score(s);
    EXPECT_LT(s.max_distance_r, 1e-9) << format_score(s);
    EXPECT_DOUBLE_EQ(s.coverage, 1.0) << format_score(s);
    EXPECT_DOUBLE_EQ(s.spurious_share, 0.0) << format_score(s);
    EXPECT_EQ(s.branch_nodes, s.truth_branch_nodes) << format_score(s);
    EXPECT_EQ(s.endpoints, s.truth_endpoints) << format_score(s);
    EXPECT_LT(s.branch_position_error_r, 1e-12) << format_score(s);
    EXPECT_LT(s.radius_error, 1e-9) << format_score(s);
  }
}

TEST(CenterlineMetrics, CountsOfTheStandardTopologies) {
  struct Case {
    Centerline truth;
    std::size_t branches;
    std::size_t ends;
  };
  const std::vector<Case> cases{
      {y_junction(6, 6, 35 * pi / 180, 1), 1, 3}, {star(5, 6, 1), 1, 5}, {cylinder(10, 1), 0, 2}};
  for (const auto& [truth, branches, ends] : cases) {
    const SkeletonScore s = score_skeleton(skeleton_of(truth), truth);
    EXPECT_EQ(s.truth_branch_nodes, branches);
    EXPECT_EQ(s.truth_endpoints, ends);
    EXPECT_EQ(s.branch_nodes, branches);
    EXPECT_EQ(s.endpoints, ends);
  }
}

TEST(CenterlineMetrics, ShiftedSkeletonScoresItsShift) {
  const Centerline truth = cylinder(10, 2.0);
  const SkeletonScore half = score_skeleton(skeleton_of(truth, {1.0, 0, 0}), truth);
  EXPECT_NEAR(half.mean_distance_r, 0.5, 1e-9) << format_score(half);
  EXPECT_NEAR(half.p95_distance_r, 0.5, 1e-9);
  EXPECT_NEAR(half.max_distance_r, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(half.coverage, 1.0);
  EXPECT_DOUBLE_EQ(half.spurious_share, 0.0);

  const SkeletonScore off = score_skeleton(skeleton_of(truth, {0, 2.4, 0}), truth);
  EXPECT_NEAR(off.mean_distance_r, 1.2, 1e-9);
  EXPECT_DOUBLE_EQ(off.coverage, 0.0);
  EXPECT_DOUBLE_EQ(off.spurious_share, 0.0);

  const SkeletonScore away = score_skeleton(skeleton_of(truth, {4.0, 0, 0}), truth);
  EXPECT_DOUBLE_EQ(away.spurious_share, 1.0);
}

TEST(CenterlineMetrics, HalfASkeletonCoversHalfTheTruth) {
  const double length = 100.0;
  const Centerline truth = cylinder(length, 1.0);
  Skeleton half;
  append_chain(half, -1, {0, 0, 0}, {0, 0, 0.5 * length}, 51);
  const SkeletonScore s = score_skeleton(half, truth);
  // The truth within 1 r of the skeleton: the first half plus one radius past its end.
  EXPECT_NEAR(s.coverage, (0.5 * length + 1.0) / length, 0.002) << format_score(s);
  EXPECT_LT(s.mean_distance_r, 1e-9);
}

TEST(CenterlineMetrics, SpurCountsAsSpuriousBeyondOneAndAHalfRadii) {
  const Centerline truth = cylinder(10.0, 1.0);
  Skeleton s = skeleton_of(truth);
  // A spur of length 5 r from the middle, perpendicular: 3.5 r of it lie beyond 1.5 r.
  int middle = -1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::abs(s.nodes[i].position.z - 5.0) < 0.045) middle = static_cast<int>(i);
  }
  ASSERT_GE(middle, 0);
  const Vec3 base = s.nodes[static_cast<std::size_t>(middle)].position;
  append_chain(s, middle, base, base + Vec3{5.0, 0, 0}, 50);
  const SkeletonScore score = score_skeleton(s, truth);
  EXPECT_NEAR(score.spurious_share, 3.5 / 15.0, 0.002) << format_score(score);
  EXPECT_EQ(score.branch_nodes, 1u);
  EXPECT_EQ(score.endpoints, 3u);
  EXPECT_NEAR(score.max_distance_r, 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(score.coverage, 1.0);
}

TEST(CenterlineMetrics, RootWithTwoChildrenIsNotABranchNode) {
  const Centerline truth = cylinder(10.0, 1.0);
  Skeleton s;
  append_chain(s, -1, {0, 0, 5}, {0, 0, 10}, 20);
  append_chain(s, 0, {0, 0, 5}, {0, 0, 0}, 20);
  const SkeletonScore score = score_skeleton(s, truth);
  EXPECT_EQ(score.branch_nodes, 0u);
  EXPECT_EQ(score.endpoints, 2u);
  EXPECT_DOUBLE_EQ(score.coverage, 1.0);
}

TEST(CenterlineMetrics, LoneNodesArePointSamplesAndEndpoints) {
  const Centerline truth = cylinder(10.0, 1.0);
  Skeleton s;
  s.nodes.push_back({{0.5, 0, 5}, 1.0, -1, -1, 0});
  s.nodes.push_back({{3.0, 0, 5}, 1.0, -1, -1, 0});
  const SkeletonScore score = score_skeleton(s, truth);
  EXPECT_EQ(score.endpoints, 2u);
  EXPECT_NEAR(score.mean_distance_r, (0.5 + 3.0) / 2.0, 1e-9);
  EXPECT_NEAR(score.max_distance_r, 3.0, 1e-9);
  EXPECT_NEAR(score.spurious_share, 0.5, 1e-12);
  // Only truth within 1 r of (0.5, 0, 5) is covered: |z - 5| <= sqrt(1 - 0.25).
  EXPECT_NEAR(score.coverage, 2.0 * std::sqrt(0.75) / 10.0, 0.02);
}

TEST(CenterlineMetrics, EmptySkeletonScoresInfinitelyFar) {
  const SkeletonScore s = score_skeleton(Skeleton{}, y_junction(6, 6, 0.6, 1));
  EXPECT_EQ(s.mean_distance_r, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.branch_position_error_r, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.coverage, 0.0);
  EXPECT_EQ(s.truth_endpoints, 3u);
  EXPECT_THROW(score_skeleton(Skeleton{}, Centerline{}), std::invalid_argument);
}

TEST(CenterlineMetrics, BranchPositionErrorIsTheJunctionsOffset) {
  const Centerline truth = y_junction(6, 6, 35 * pi / 180, 2.0);
  const SkeletonScore s = score_skeleton(skeleton_of(truth, {0.6, 0, 0}), truth);
  EXPECT_NEAR(s.branch_position_error_r, 0.3, 1e-12);
  Skeleton no_branch;
  append_chain(no_branch, -1, {0, 0, 0}, {0, 0, 6}, 30);
  EXPECT_EQ(score_skeleton(no_branch, truth).branch_position_error_r,
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(score_skeleton(no_branch, cylinder(6, 1)).branch_position_error_r, 0.0);
}

TEST(CenterlineMetrics, RadiusErrorIsRelative) {
  const Centerline truth = random_tree({});
  const SkeletonScore s = score_skeleton(skeleton_of(truth, {}, 1.2), truth);
  EXPECT_NEAR(s.radius_error, 0.2, 1e-9);
}

TEST(CenterlineMetrics, FormatsOneLine) {
  const Centerline truth = y_junction(6, 6, 0.6, 1);
  const std::string line = format_score(score_skeleton(skeleton_of(truth), truth));
  EXPECT_NE(line.find("coverage 100.0%"), std::string::npos) << line;
  EXPECT_NE(line.find("branches 1/1 ends 3/3"), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
}

TEST(CenterlineMetrics, TenThousandNodeSkeletonScoresQuickly) {
  RandomTreeOptions options;
  options.depth = 6;
  const Centerline truth = random_tree(options);
  // A skeleton as big as the truth (about 10^4 nodes), slightly off it.
  Skeleton skeleton = skeleton_of(truth, {0.05, 0.05, 0});
  const auto start = std::chrono::steady_clock::now();
  const SkeletonScore s = score_skeleton(skeleton, truth);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("score_skeleton: %zu skeleton nodes vs %zu truth vertices: %.3f s\n", skeleton.size(),
              truth.nodes.size(), seconds);
  EXPECT_GT(s.coverage, 0.99);
  EXPECT_LT(seconds, 30.0);  // only a guard: Debug and sanitizer builds run here too
}

}  // namespace
}  // namespace geoskel::test
