// End-to-end: synthetic tubes with known centerlines through extract_skeleton, scored against
// the truth, and the invariants every result must keep.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>

#include "geoskel/error.hpp"
#include "geoskel/extract_skeleton.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "refine/skeleton_runs.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

constexpr double kPi = 3.14159265358979323846;

test::SyntheticShape sampled(const char* name, test::Centerline truth, std::size_t points = 20000,
                             std::uint64_t seed = 1) {
  test::SampleOptions options;
  options.point_count = points;
  options.seed = seed;
  return test::make_synthetic_shape(name, std::move(truth), options);
}

test::SkeletonScore run_and_score(const test::SyntheticShape& shape, Result* out = nullptr,
                                  const Params& params = {}) {
  Result result = extract_skeleton(shape.cloud, params);
  test::SkeletonScore score = test::score_skeleton(result.skeleton, shape.truth);
  if (out != nullptr) *out = std::move(result);
  return score;
}

TEST(ExtractSkeleton, YJunctionHasOneBranchNodeAndThreeEnds) {
  const auto shape = sampled("y", test::y_junction(6.0, 6.0, 35.0 * kPi / 180.0, 1.0));
  const test::SkeletonScore score = run_and_score(shape);
  SCOPED_TRACE(test::format_score(score));
  EXPECT_LT(score.mean_distance_r, 0.25);
  EXPECT_GT(score.coverage, 0.95);
  EXPECT_EQ(score.branch_nodes, 1u);
  EXPECT_EQ(score.endpoints, 3u);
  EXPECT_LT(score.branch_position_error_r, 1.0);
}

TEST(ExtractSkeleton, CylinderIsOneBranchWithoutBranchNodes) {
  const auto shape = sampled("cylinder", test::cylinder(10.0, 1.0));
  Result result;
  const test::SkeletonScore score = run_and_score(shape, &result);
  SCOPED_TRACE(test::format_score(score));
  EXPECT_EQ(score.branch_nodes, 0u);
  EXPECT_EQ(score.endpoints, 2u);
  EXPECT_EQ(count_roots(result.skeleton), 1u);
  EXPECT_LT(score.mean_distance_r, 0.2);
  EXPECT_GT(score.coverage, 0.97);
  EXPECT_LT(score.radius_error, 0.1);
}

TEST(ExtractSkeleton, BentTubeFollowsTheBend) {
  // The paper's Figure 2.b: a shape whose main axis of inertia is useless.
  const auto shape = sampled("half torus", test::half_torus(6.0, 1.0));
  const test::SkeletonScore score = run_and_score(shape);
  SCOPED_TRACE(test::format_score(score));
  EXPECT_LT(score.mean_distance_r, 0.25);
  EXPECT_GT(score.coverage, 0.95);
  EXPECT_EQ(score.branch_nodes, 0u);
  EXPECT_EQ(score.endpoints, 2u);
}

TEST(ExtractSkeleton, HelixAndStarKeepTheirTopology) {
  const auto helix = sampled("helix", test::helix(4.0, 6.0, 2.0, 1.0));
  const test::SkeletonScore h = run_and_score(helix);
  EXPECT_EQ(h.endpoints, 2u) << test::format_score(h);
  EXPECT_GT(h.coverage, 0.95) << test::format_score(h);
  const auto star = sampled("star", test::star(5, 7.0, 1.0));
  const test::SkeletonScore s = run_and_score(star);
  EXPECT_EQ(s.endpoints, 5u) << test::format_score(s);
  EXPECT_GT(s.coverage, 0.95) << test::format_score(s);
  EXPECT_LT(s.mean_distance_r, 0.35) << test::format_score(s);
}

TEST(ExtractSkeleton, BranchingTreeIsCovered) {
  test::RandomTreeOptions tree;
  tree.depth = 3;
  tree.seed = 3;
  const auto shape = sampled("tree", test::random_tree(tree), 40000);
  const test::SkeletonScore score = run_and_score(shape);
  SCOPED_TRACE(test::format_score(score));
  EXPECT_GT(score.coverage, 0.9);
  EXPECT_LT(score.spurious_share, 0.05);
  EXPECT_EQ(score.endpoints, score.truth_endpoints);
}

/// The largest distance, in the tip's radius, from a true tip to the nearest skeleton tip.
double farthest_tip_gap(const Skeleton& skeleton, const test::Centerline& truth) {
  const std::vector<std::uint32_t> children = child_counts(skeleton);
  std::vector<Vec3> ends;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (detail::is_curve_end(skeleton, i, children[i])) ends.push_back(skeleton.nodes[i].position);
  }
  const std::vector<std::size_t> degree = test::centerline_degrees(truth);
  double worst = 0.0;
  for (std::size_t t = 0; t < truth.nodes.size(); ++t) {
    if (degree[t] != 1) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& e : ends) nearest = std::min(nearest, distance(e, truth.nodes[t].position));
    worst = std::max(worst, nearest / truth.nodes[t].radius);
  }
  return worst;
}

TEST(ExtractSkeleton, TipsReachTheCentresOfTheirCaps) {
  // The last sections of a closed tip are its cap's rings, trimmed, and a thin tip's last
  // levels are crossed sparsely: without the extension, the depth-5 tree's farthest tip ended
  // 2.3 r short of its cap's centre, with it 0.9 r.
  test::RandomTreeOptions tree;
  tree.depth = 5;
  const auto shape = sampled("tree", test::random_tree(tree), 20000);
  const Result result = extract_skeleton(shape.cloud);
  EXPECT_LT(farthest_tip_gap(result.skeleton, shape.truth), 1.0);
  Params short_tips;
  short_tips.extend_tips = false;
  EXPECT_GT(farthest_tip_gap(extract_skeleton(shape.cloud, short_tips).skeleton, shape.truth), 1.5);
}

TEST(ExtractSkeleton, EveryPointBelongsToOneNodeOfItsComponent) {
  const auto shape = sampled("y", test::y_junction(6.0, 6.0, 35.0 * kPi / 180.0, 1.0), 8000);
  const Result result = extract_skeleton(shape.cloud);
  ASSERT_EQ(result.labels.node.size(), shape.cloud.size());
  std::set<std::int32_t> used;
  for (std::size_t i = 0; i < shape.cloud.size(); ++i) {
    const std::int32_t node = result.labels.node[i];
    ASSERT_GE(node, 0);
    ASSERT_LT(static_cast<std::size_t>(node), result.skeleton.size());
    EXPECT_EQ(result.skeleton.nodes[static_cast<std::size_t>(node)].component,
              result.labels.component[i]);
    used.insert(node);
  }
  // Most nodes own points: the decomposition is not collapsed onto a few nodes.
  EXPECT_GT(used.size(), result.skeleton.size() / 2);
  for (std::size_t i = 0; i < result.skeleton.size(); ++i) {
    EXPECT_LT(result.skeleton.nodes[i].parent, static_cast<std::int32_t>(i));
  }
}

TEST(ExtractSkeleton, OutliersAreLeftOutAndCounted) {
  // 1 % of the points uniform in the bounding box: without the filter their links short-cut
  // the geodesic distance across the Y and the skeleton runs through empty space.
  test::SampleOptions options;
  options.point_count = 20000;
  options.outlier_fraction = 0.01;
  const auto shape =
      test::make_synthetic_shape("y", test::y_junction(6.0, 6.0, 35.0 * kPi / 180.0, 1.0), options);
  Result result;
  const test::SkeletonScore score = run_and_score(shape, &result);
  SCOPED_TRACE(test::format_score(score));
  EXPECT_LT(score.mean_distance_r, 0.25);
  EXPECT_LT(score.spurious_share, 0.02);
  EXPECT_EQ(score.branch_nodes, 1u);
  EXPECT_EQ(score.endpoints, 3u);
  EXPECT_GT(result.outlier_count + result.dropped_component_points, 50u);
  EXPECT_EQ(count_roots(result.skeleton), 1u);
  std::size_t left_out = 0;
  for (std::int32_t node : result.labels.node) left_out += node < 0 ? 1 : 0;
  EXPECT_EQ(left_out, result.outlier_count + result.dropped_component_points);
  // The paper's graph, without the filter, is thrown across the shape.
  Params paper;
  apply_paper_method(paper);
  paper.section_rule = SectionRule::kBand;
  paper.min_neighbor_count = 10;
  const test::SkeletonScore unfiltered = run_and_score(shape, nullptr, paper);
  EXPECT_GT(unfiltered.spurious_share, 0.1) << test::format_score(unfiltered);
}

TEST(ExtractSkeleton, ATubeSeenFromOneSideKeepsItsAxis) {
  // A single scanner position sees half of every ring: the barycenter of a half ring lies
  // 2r/pi = 0.64 r off the axis, the fitted cylinder's axis on it (fit_arcs_along_chains:
  // 0.12 r; 0.26 r with circles in the sections' own planes, 0.2 r without the pieces of split
  // rings filled in from the arcs around them).
  test::SampleOptions options;
  options.point_count = 20000;
  options.view_direction = {1.0, 0.3, 0.2};
  const auto shape = test::make_synthetic_shape("cylinder", test::cylinder(10.0, 1.0), options);
  const test::SkeletonScore fitted = run_and_score(shape);
  EXPECT_LT(fitted.mean_distance_r, 0.2) << test::format_score(fitted);
  EXPECT_EQ(fitted.endpoints, 2u) << test::format_score(fitted);
  Params barycenters;
  barycenters.fit_circles = false;
  const test::SkeletonScore plain = run_and_score(shape, nullptr, barycenters);
  EXPECT_GT(plain.mean_distance_r, 0.5) << test::format_score(plain);
}

TEST(ExtractSkeleton, BranchNodesOfATreeSeenFromOneSideMeetOnTheAxes) {
  // Branch nodes are placed from lines through the half rings' barycenters, 0.64 r off the
  // axes; once the chains are on their arcs' axes they are placed again from those. Without
  // that second placement this tree's junctions were 0.57 r off on average and its mean
  // distance 0.11 r; with it 0.23 r and 0.05 r.
  test::RandomTreeOptions tree;
  tree.depth = 3;
  test::SampleOptions options;
  options.point_count = 20000;
  options.seed = 7;
  options.view_direction = Vec3{1.0, 0.3, 0.2} / norm(Vec3{1.0, 0.3, 0.2});
  const auto shape = test::make_synthetic_shape("tree", test::random_tree(tree), options);
  const test::SkeletonScore score = run_and_score(shape);
  SCOPED_TRACE(test::format_score(score));
  EXPECT_EQ(score.branch_nodes, score.truth_branch_nodes);
  EXPECT_LT(score.branch_position_error_r, 0.35);
  EXPECT_LT(score.mean_distance_r, 0.08);
}

TEST(ExtractSkeleton, SeparateCloudsGiveOneTreeEach) {
  const auto a = sampled("a", test::cylinder(8.0, 1.0), 6000, 1);
  const auto b = sampled("b", test::cylinder(8.0, 1.0), 6000, 2);
  PointCloud both = a.cloud;
  for (const Vec3& p : b.cloud.points) both.points.push_back(p + Vec3{50.0, 0.0, 0.0});
  const Result result = extract_skeleton(both);
  ASSERT_EQ(result.components.size(), 2u);
  EXPECT_EQ(count_roots(result.skeleton), 2u);
  EXPECT_EQ(count_branch_nodes(result.skeleton), 0u);
  EXPECT_EQ(result.components[0].point_count + result.components[1].point_count, both.size());
  EXPECT_GT(result.components[1].node_count, 20u);
}

TEST(ExtractSkeleton, ACloudApartAtTheFloorOrderIsJoinedWithoutRaisingN) {
  // A cylinder with a band of its surface missing (a gap in the scan): the 10 nearest
  // neighbours stay on either side of it, the 24 nearest reach across.
  auto shape = sampled("cylinder", test::cylinder(10.0, 1.0), 5000);
  std::erase_if(shape.cloud.points, [](const Vec3& p) { return p.z > 4.8 && p.z < 5.22; });
  const Params defaults;
  ASSERT_EQ(find_connected_components(build_neighborhood_graph(shape.cloud, 10, 10, 24)).count(),
            2u);
  ASSERT_EQ(find_connected_components(build_neighborhood_graph(shape.cloud, 24, 10, 24)).count(),
            1u);
  Result result;
  const test::SkeletonScore score = run_and_score(shape, &result);
  SCOPED_TRACE(test::format_score(score));
  EXPECT_EQ(result.params.neighbor_count, defaults.min_neighbor_count);
  EXPECT_EQ(result.join_count, 1u);
  EXPECT_EQ(result.components.size(), 1u);
  EXPECT_EQ(count_roots(result.skeleton), 1u);
  EXPECT_EQ(score.branch_nodes, 0u);
  EXPECT_EQ(score.endpoints, 2u);
  // The far side's front starts from the join's end, so its first sections are arcs around
  // that point: 0.20 r (with n raised to 20, where a few edges reach across, 0.22 r).
  EXPECT_LT(score.mean_distance_r, 0.25);
  EXPECT_GT(score.coverage, 0.97);
}

TEST(ExtractSkeleton, SameOutputForOneAndTwoThreads) {
  const auto shape = sampled("y", test::y_junction(6.0, 6.0, 35.0 * kPi / 180.0, 1.0), 15000);
  Params one;
  one.threads = 1;
  Params two;
  two.threads = 2;
  const Result a = extract_skeleton(shape.cloud, one);
  const Result b = extract_skeleton(shape.cloud, two);
  ASSERT_EQ(a.skeleton.size(), b.skeleton.size());
  for (std::size_t i = 0; i < a.skeleton.size(); ++i) {
    EXPECT_EQ(a.skeleton.nodes[i].position, b.skeleton.nodes[i].position);
    EXPECT_EQ(a.skeleton.nodes[i].radius, b.skeleton.nodes[i].radius);
    EXPECT_EQ(a.skeleton.nodes[i].parent, b.skeleton.nodes[i].parent);
  }
  EXPECT_EQ(a.labels.node, b.labels.node);
  EXPECT_EQ(a.labels.distance, b.labels.distance);
}

TEST(ExtractSkeleton, ThePapersLiteralSplitShattersRings) {
  // The trap measured in the README: the 2-NN split cut at the median second-neighbour
  // distance breaks every ring of a plain cylinder into many sections.
  const auto shape = sampled("cylinder", test::cylinder(10.0, 1.0));
  Params paper;
  apply_paper_method(paper);
  const Result literal = extract_skeleton(shape.cloud, paper);
  const Result ours = extract_skeleton(shape.cloud);
  EXPECT_GT(literal.skeleton.size(), 20 * ours.skeleton.size());
  EXPECT_EQ(count_branch_nodes(ours.skeleton), 0u);
}

TEST(ExtractSkeleton, ReportsTheParametersItChose) {
  const auto shape = sampled("cylinder", test::cylinder(10.0, 1.0), 5000);
  const Result result = extract_skeleton(shape.cloud);
  EXPECT_GE(result.params.neighbor_count, Params{}.min_neighbor_count);
  EXPECT_GT(result.params.level_count, 10);
  ASSERT_EQ(result.components.size(), 1u);
  EXPECT_EQ(result.components[0].level_count, result.params.level_count);
  EXPECT_GT(result.components[0].max_distance, 9.0);
  EXPECT_GT(result.mean_edge_length, 0.0);
  EXPECT_FALSE(result.timings.empty());
}

TEST(ExtractSkeleton, GivenSourceIsUsed) {
  const auto shape = sampled("cylinder", test::cylinder(10.0, 1.0), 5000);
  Params params;
  params.source = parse_source("lowest-z");
  const Result result = extract_skeleton(shape.cloud, params);
  const Vec3 source = shape.cloud.points[result.components[0].source];
  for (const Vec3& p : shape.cloud.points) ASSERT_GE(p.z, source.z);
  // The root is at the source's end.
  EXPECT_LT(result.skeleton.nodes[0].position.z, 2.0);
}

ErrorKind kind_of(const PointCloud& cloud, const Params& params = {}) {
  try {
    extract_skeleton(cloud, params);
  } catch (const Error& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no error";
  return ErrorKind::kIo;
}

TEST(ExtractSkeleton, DegenerateCloudsAreClearErrors) {
  EXPECT_EQ(kind_of(PointCloud{}), ErrorKind::kBadGeometry);
  EXPECT_EQ(kind_of(PointCloud{{{1, 2, 3}}}), ErrorKind::kBadGeometry);
  EXPECT_EQ(kind_of(PointCloud{{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}}), ErrorKind::kBadGeometry);
  EXPECT_EQ(kind_of(PointCloud{{{0, 0, 0}, {1, 0, std::nan("")}, {0, 1, 0}}}),
            ErrorKind::kBadGeometry);
  Params fixed;
  fixed.neighbor_count = 8;
  EXPECT_EQ(kind_of(PointCloud{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, fixed),
            ErrorKind::kBadGeometry);
  Params bad;
  bad.alpha = 0.9;
  bad.beta = 0.1;
  EXPECT_EQ(kind_of(PointCloud{{{0, 0, 0}, {1, 0, 0}}}, bad), ErrorKind::kBadParams);
}

TEST(ExtractSkeleton, TinyAndFlatCloudsStillGetASkeleton) {
  // Collinear points: a line is a valid (degenerate) tube.
  PointCloud line;
  for (int i = 0; i < 200; ++i) line.points.push_back({0.01 * i, 0.0, 0.0});
  const Result a = extract_skeleton(line);
  EXPECT_GE(a.skeleton.size(), 1u);
  EXPECT_EQ(count_roots(a.skeleton), 1u);
  // Three points: fewer than the automatic n's floor, which clamps to size - 1.
  const Result b = extract_skeleton(PointCloud{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}});
  EXPECT_GE(b.skeleton.size(), 1u);
  // Duplicates among ordinary points.
  PointCloud dup = line;
  for (int i = 0; i < 50; ++i) dup.points.push_back(line.points[10]);
  EXPECT_NO_THROW(extract_skeleton(dup));
}

}  // namespace
}  // namespace geoskel
