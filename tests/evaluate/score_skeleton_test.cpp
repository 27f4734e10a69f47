// score_skeleton against synthetic truths whose centerline is known exactly.

#include "geoskel/evaluate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "geoskel/error.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

using test::Centerline;
using test::cylinder;
using test::half_torus;
using test::helix;
using test::random_tree;
using test::RandomTreeOptions;
using test::star;
using test::t_junction;
using test::u_shape;
using test::y_junction;

constexpr double pi = std::numbers::pi;

/// The library scored against the truth as a reference skeleton (its radii: the local r).
SkeletonScore score_against(const Skeleton& skeleton, const Centerline& truth) {
  return score_skeleton(skeleton, test::to_skeleton(truth));
}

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

TEST(ScoreSkeleton, TruthAgainstItselfIsPerfect) {
  const std::vector<Centerline> truths{cylinder(10, 1),      half_torus(4, 1),
                                       helix(3, 4, 2, 0.6),  y_junction(6, 6, 35 * pi / 180, 1),
                                       t_junction(12, 6, 1), star(5, 6, 1),
                                       u_shape(1, 1, 8),     random_tree({})};
  for (const auto& truth : truths) {
    const SkeletonScore s = score_against(skeleton_of(truth), truth);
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

TEST(ScoreSkeleton, CountsOfTheStandardTopologies) {
  struct Case {
    Centerline truth;
    std::size_t branches;
    std::size_t ends;
  };
  const std::vector<Case> cases{
      {y_junction(6, 6, 35 * pi / 180, 1), 1, 3}, {star(5, 6, 1), 1, 5}, {cylinder(10, 1), 0, 2}};
  for (const auto& [truth, branches, ends] : cases) {
    const SkeletonScore s = score_against(skeleton_of(truth), truth);
    EXPECT_EQ(s.truth_branch_nodes, branches);
    EXPECT_EQ(s.truth_endpoints, ends);
    EXPECT_EQ(s.branch_nodes, branches);
    EXPECT_EQ(s.endpoints, ends);
  }
}

TEST(ScoreSkeleton, ShiftedSkeletonScoresItsShift) {
  const Centerline truth = cylinder(10, 2.0);
  const SkeletonScore half = score_against(skeleton_of(truth, {1.0, 0, 0}), truth);
  EXPECT_NEAR(half.mean_distance_r, 0.5, 1e-9) << format_score(half);
  EXPECT_NEAR(half.p95_distance_r, 0.5, 1e-9);
  EXPECT_NEAR(half.max_distance_r, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(half.coverage, 1.0);
  EXPECT_DOUBLE_EQ(half.spurious_share, 0.0);

  const SkeletonScore off = score_against(skeleton_of(truth, {0, 2.4, 0}), truth);
  EXPECT_NEAR(off.mean_distance_r, 1.2, 1e-9);
  EXPECT_DOUBLE_EQ(off.coverage, 0.0);
  EXPECT_DOUBLE_EQ(off.spurious_share, 0.0);

  const SkeletonScore away = score_against(skeleton_of(truth, {4.0, 0, 0}), truth);
  EXPECT_DOUBLE_EQ(away.spurious_share, 1.0);
}

TEST(ScoreSkeleton, HalfASkeletonCoversHalfTheTruth) {
  const double length = 100.0;
  const Centerline truth = cylinder(length, 1.0);
  Skeleton half;
  append_chain(half, -1, {0, 0, 0}, {0, 0, 0.5 * length}, 51);
  const SkeletonScore s = score_against(half, truth);
  // The truth within 1 r of the skeleton: the first half plus one radius past its end.
  EXPECT_NEAR(s.coverage, (0.5 * length + 1.0) / length, 0.002) << format_score(s);
  EXPECT_LT(s.mean_distance_r, 1e-9);
}

TEST(ScoreSkeleton, SpurCountsAsSpuriousBeyondOneAndAHalfRadii) {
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
  const SkeletonScore score = score_against(s, truth);
  EXPECT_NEAR(score.spurious_share, 3.5 / 15.0, 0.002) << format_score(score);
  EXPECT_EQ(score.branch_nodes, 1u);
  EXPECT_EQ(score.endpoints, 3u);
  EXPECT_NEAR(score.max_distance_r, 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(score.coverage, 1.0);
}

TEST(ScoreSkeleton, RootWithTwoChildrenIsNotABranchNode) {
  const Centerline truth = cylinder(10.0, 1.0);
  Skeleton s;
  append_chain(s, -1, {0, 0, 5}, {0, 0, 10}, 20);
  append_chain(s, 0, {0, 0, 5}, {0, 0, 0}, 20);
  const SkeletonScore score = score_against(s, truth);
  EXPECT_EQ(score.branch_nodes, 0u);
  EXPECT_EQ(score.endpoints, 2u);
  EXPECT_DOUBLE_EQ(score.coverage, 1.0);
}

TEST(ScoreSkeleton, LoneNodesArePointSamplesAndEndpoints) {
  const Centerline truth = cylinder(10.0, 1.0);
  Skeleton s;
  s.nodes.push_back({{0.5, 0, 5}, 1.0, -1, -1, 0});
  s.nodes.push_back({{3.0, 0, 5}, 1.0, -1, -1, 0});
  const SkeletonScore score = score_against(s, truth);
  EXPECT_EQ(score.endpoints, 2u);
  EXPECT_NEAR(score.mean_distance_r, (0.5 + 3.0) / 2.0, 1e-9);
  EXPECT_NEAR(score.max_distance_r, 3.0, 1e-9);
  EXPECT_NEAR(score.spurious_share, 0.5, 1e-12);
  // Only truth within 1 r of (0.5, 0, 5) is covered: |z - 5| <= sqrt(1 - 0.25).
  EXPECT_NEAR(score.coverage, 2.0 * std::sqrt(0.75) / 10.0, 0.02);
}

TEST(ScoreSkeleton, EmptySkeletonScoresInfinitelyFar) {
  const SkeletonScore s = score_against(Skeleton{}, y_junction(6, 6, 0.6, 1));
  EXPECT_EQ(s.mean_distance_r, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.branch_position_error_r, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.coverage, 0.0);
  EXPECT_EQ(s.truth_endpoints, 3u);
  EXPECT_THROW(score_skeleton(Skeleton{}, Skeleton{}), Error);
}

TEST(ScoreSkeleton, BranchPositionErrorIsTheJunctionsOffset) {
  const Centerline truth = y_junction(6, 6, 35 * pi / 180, 2.0);
  const SkeletonScore s = score_against(skeleton_of(truth, {0.6, 0, 0}), truth);
  EXPECT_NEAR(s.branch_position_error_r, 0.3, 1e-12);
  Skeleton no_branch;
  append_chain(no_branch, -1, {0, 0, 0}, {0, 0, 6}, 30);
  EXPECT_EQ(score_against(no_branch, truth).branch_position_error_r,
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(score_against(no_branch, cylinder(6, 1)).branch_position_error_r, 0.0);
}

TEST(ScoreSkeleton, RadiusErrorIsRelative) {
  const Centerline truth = random_tree({});
  const SkeletonScore s = score_against(skeleton_of(truth, {}, 1.2), truth);
  EXPECT_NEAR(s.radius_error, 0.2, 1e-9);
}

TEST(ScoreSkeleton, FormatsOneLine) {
  const Centerline truth = y_junction(6, 6, 0.6, 1);
  const std::string line = format_score(score_against(skeleton_of(truth), truth));
  EXPECT_NE(line.find("coverage 100.0%"), std::string::npos) << line;
  EXPECT_NE(line.find("branches 1/1 ends 3/3"), std::string::npos) << line;
  EXPECT_EQ(line.find('\n'), std::string::npos);
}

TEST(ScoreSkeleton, TenThousandNodeSkeletonScoresQuickly) {
  RandomTreeOptions options;
  options.depth = 6;
  const Centerline truth = random_tree(options);
  // A skeleton as big as the truth (about 10^4 nodes), slightly off it.
  Skeleton skeleton = skeleton_of(truth, {0.05, 0.05, 0});
  const auto start = std::chrono::steady_clock::now();
  const SkeletonScore s = score_against(skeleton, truth);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("score_skeleton: %zu skeleton nodes vs %zu truth vertices: %.3f s\n", skeleton.size(),
              truth.nodes.size(), seconds);
  EXPECT_GT(s.coverage, 0.99);
  EXPECT_LT(seconds, 30.0);  // only a guard: Debug and sanitizer builds run here too
}

/// The truth as a reference without radii, as read from an OBJ polyline file.
Skeleton without_radii(const Centerline& truth) {
  Skeleton reference = test::to_skeleton(truth);
  for (auto& node : reference.nodes) node.radius = 0.0;
  return reference;
}

TEST(ScoreSkeleton, ReferenceWithoutRadiiScoresInCloudUnits) {
  const Centerline truth = cylinder(10.0, 2.0);
  const SkeletonScore s = score_skeleton(skeleton_of(truth, {1.0, 0, 0}), without_radii(truth));
  EXPECT_FALSE(s.in_reference_radii);
  EXPECT_NEAR(s.mean_distance_r, 1.0, 1e-9) << format_score(s);  // 1 cloud unit, not 0.5 r
  EXPECT_TRUE(std::isnan(s.radius_error));
  const std::string line = format_score(s);
  EXPECT_NE(line.find("mean 1u"), std::string::npos) << line;
  EXPECT_NE(line.find("radius-err n/a"), std::string::npos) << line;
}

TEST(ScoreSkeleton, CallersRadiusIsTheScale) {
  const Centerline truth = cylinder(10.0, 2.0);
  ScoreOptions options;
  options.reference_radius = 4.0;
  const SkeletonScore s =
      score_skeleton(skeleton_of(truth, {1.0, 0, 0}), without_radii(truth), options);
  EXPECT_TRUE(s.in_reference_radii);
  EXPECT_NEAR(s.mean_distance_r, 0.25, 1e-9) << format_score(s);
  EXPECT_TRUE(std::isnan(s.radius_error));  // a scale, nothing measured to compare with
  // Over a reference with radii the option is the scale, and the radii still give the error.
  const SkeletonScore own =
      score_skeleton(skeleton_of(truth, {1.0, 0, 0}, 1.5), test::to_skeleton(truth), options);
  EXPECT_NEAR(own.mean_distance_r, 0.25, 1e-9);
  EXPECT_NEAR(own.radius_error, 0.5, 1e-9);
}

TEST(ScoreSkeleton, MissingRadiiTakeTheMedianOfTheOthers) {
  const Centerline truth = cylinder(10.0, 2.0);
  Skeleton reference = test::to_skeleton(truth);
  reference.nodes.front().radius = 0.0;
  reference.nodes.back().radius = std::nan("");
  const SkeletonScore s = score_skeleton(skeleton_of(truth, {1.0, 0, 0}), reference);
  EXPECT_TRUE(s.in_reference_radii);
  EXPECT_NEAR(s.mean_distance_r, 0.5, 1e-9) << format_score(s);
  EXPECT_LT(s.radius_error, 1e-9);
}

TEST(ScoreSkeleton, SkeletonAgainstAnotherSkeleton) {
  // Two extractions compared with each other: the order of the nodes does not matter.
  const Centerline truth = y_junction(6, 6, 35 * pi / 180, 1.0);
  Skeleton reversed = skeleton_of(truth);
  std::reverse(reversed.nodes.begin(), reversed.nodes.end());
  const auto last = static_cast<std::int32_t>(reversed.size()) - 1;
  for (auto& node : reversed.nodes) node.parent = node.parent < 0 ? -1 : last - node.parent;
  const SkeletonScore s = score_skeleton(reversed, test::to_skeleton(truth));
  EXPECT_LT(s.mean_distance_r, 1e-9);
  EXPECT_EQ(s.branch_nodes, 1u);
  EXPECT_EQ(s.endpoints, 3u);
}

TEST(ScoreSkeleton, RejectsBadReferencesAndOptions) {
  const Skeleton good = test::to_skeleton(cylinder(10.0, 1.0));
  Skeleton bad = good;
  bad.nodes[3].position.x = std::numeric_limits<double>::infinity();
  EXPECT_THROW(score_skeleton(good, bad), Error);
  ScoreOptions options;
  options.reference_radius = -1.0;
  try {
    score_skeleton(good, good, options);
    ADD_FAILURE() << "no error for a negative radius";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadParams);
  }
}

}  // namespace
}  // namespace geoskel
