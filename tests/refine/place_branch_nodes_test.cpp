#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "geoskel/refine_skeleton.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Appends nodes at `from + direction * (step * 1..count)`, chained from `parent`; returns the
/// last node's index.
std::int32_t append_run(Skeleton& s, std::int32_t parent, Vec3 from, Vec3 direction, double step,
                        int count, double radius) {
  for (int i = 1; i <= count; ++i) {
    SkeletonNode n;
    n.position = from + direction * (step * i);
    n.parent = parent;
    n.radius = radius;
    s.nodes.push_back(n);
    parent = static_cast<std::int32_t>(s.nodes.size() - 1);
  }
  return parent;
}

std::int32_t append_node(Skeleton& s, std::int32_t parent, Vec3 position, double radius) {
  SkeletonNode n;
  n.position = position;
  n.parent = parent;
  n.radius = radius;
  s.nodes.push_back(n);
  return static_cast<std::int32_t>(s.nodes.size() - 1);
}

std::vector<std::size_t> branch_nodes(const Skeleton& s) {
  std::vector<int> children(s.size(), 0);
  for (const SkeletonNode& n : s.nodes) {
    if (n.parent >= 0) ++children[static_cast<std::size_t>(n.parent)];
  }
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (children[i] >= 2) out.push_back(i);
  }
  return out;
}

double distance_to_z_axis(Vec3 p) { return std::hypot(p.x, p.y); }

std::string describe(Vec3 p) {
  return std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z);
}

/// Places the branch nodes and returns where the one branch node left is (NaN, and a failed
/// expectation, when there is not exactly one).
Vec3 place_and_find_the_junction(Skeleton& s) {
  place_branch_nodes(s);
  const std::vector<std::size_t> branches = branch_nodes(s);
  EXPECT_EQ(branches.size(), 1u);
  if (branches.size() != 1) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  return s.nodes[branches[0]].position;
}

/// Two arms of radius 1 from the origin at +-45 degrees in the xz plane, chained from `split`:
/// each arm's first section past the crotch (2 r out), then the arm straight on.
void append_arms_at_45_degrees(Skeleton& s, std::int32_t split) {
  const double c = std::cos(kPi / 4);
  for (const double side : {-1.0, 1.0}) {
    const Vec3 direction{side * c, 0, c};
    append_run(s, split, direction * 2.0, direction, 0.25, 24, 1.0);
  }
}

/// A symmetric Y of radius 1 whose level sets (from the stem's base) split late: the stem runs
/// up the z axis to the true junction at z = 0, merged sections go on up to the split at
/// z = 1.5, and the arms leave the junction at +-45 degrees.
Skeleton late_split_y() {
  Skeleton s;
  std::int32_t at = append_node(s, -1, {0, 0, -8}, 1.0);
  at = append_run(s, at, {0, 0, -8}, {0, 0, 1}, 0.25, 32, 1.0);  // up to the junction
  at = append_run(s, at, {0, 0, 0}, {0, 0, 1}, 0.25, 6, 1.6);    // merged rings to z = 1.5
  append_arms_at_45_degrees(s, at);
  return s;
}

TEST(PlaceBranchNodes, LateSplitMovesBackToTheJunction) {
  Skeleton s = late_split_y();
  const Vec3 junction = place_and_find_the_junction(s);
  EXPECT_LT(norm(junction), 0.3) << describe(junction);
  // The merged rings are gone: no node of the stem lies between the junction and the split.
  for (const SkeletonNode& n : s.nodes) {
    if (distance_to_z_axis(n.position) < 0.1 && n.position.z > 0.3) {
      ADD_FAILURE() << "merged node left at z = " << n.position.z;
    }
  }
}

/// A Y of thin twigs (radius 0.25, 90 degrees apart) on a stem of radius 0.35 whose level sets
/// split much later than the twigs' own crotch: merged rings from the junction at z = 0 up to
/// z = 1.5, beyond 2 crotch + r = 0.96 (the thin twigs of a planar scan, whose contours the
/// bridges join across a plane spacing).
Skeleton thin_y_split_beyond_its_crotch() {
  Skeleton s;
  std::int32_t at = append_node(s, -1, {0, 0, -8}, 0.35);
  at = append_run(s, at, {0, 0, -8}, {0, 0, 1}, 0.25, 32, 0.35);  // up to the junction
  at = append_run(s, at, {0, 0, 0}, {0, 0, 1}, 0.25, 6, 0.6);     // merged rings to z = 1.5
  const double c = std::cos(kPi / 4);
  for (const double side : {-1.0, 1.0}) {
    const Vec3 direction{side * c, 0, c};
    append_run(s, at, direction * 2.2, direction, 0.25, 24, 0.25);  // from past the split
  }
  return s;
}

TEST(PlaceBranchNodes, SplitFarBeyondTheCrotchStillMovesBackToTheJunction) {
  Skeleton s = thin_y_split_beyond_its_crotch();
  const Vec3 junction = place_and_find_the_junction(s);
  EXPECT_LT(norm(junction), 0.1) << describe(junction);
  for (const SkeletonNode& n : s.nodes) {
    if (distance_to_z_axis(n.position) < 0.05 && n.position.z > 0.1) {
      ADD_FAILURE() << "merged node left at z = " << n.position.z;
    }
  }
}

/// A trunk of radius 1 down the z axis from its top at z = 10 (where the source is) and a twig
/// of radius 0.25 from the junction at z = 5, leaning 50 degrees from the trunk's upward axis.
/// The twig is reached from the trunk's surface before the fronts get to the junction: the
/// level set splits at z = 5.8, off the axis towards the twig, and the sections above that
/// bulge towards the twig's footprint.
Skeleton early_split_twig() {
  const double tilt = 50.0 * kPi / 180.0;
  const Vec3 twig{std::sin(tilt), 0, std::cos(tilt)};
  Skeleton s;
  std::int32_t at = append_node(s, -1, {0, 0, 10}, 1.0);
  at = append_run(s, at, {0, 0, 10}, {0, 0, -1}, 0.08, 50, 1.0);  // down to z = 6
  // The bulge: sections that hold a ring of the trunk and the twig's footprint.
  for (int i = 1; i <= 3; ++i) {
    at = append_node(s, at, {0.15 * i, 0, 6.0 - 0.07 * i}, 1.0 + 0.1 * i);
  }
  const std::int32_t split = at;  // at (0.45, 0, 5.79)
  // The trunk below, from the section just below the split.
  append_run(s, split, {0, 0, 5.8}, {0, 0, -1}, 0.08, 70, 1.0);
  // The twig, from its first section clear of the trunk.
  append_run(s, split, Vec3{0, 0, 5} + twig * 1.5, twig, 0.08, 50, 0.25);
  return s;
}

TEST(PlaceBranchNodes, EarlySplitMovesForwardOntoTheJunction) {
  Skeleton s = early_split_twig();
  const Vec3 junction = place_and_find_the_junction(s);
  EXPECT_LT(distance(junction, {0, 0, 5}), 0.2) << describe(junction);
  // Neither the bulge nor the trunk's sections above the junction are left: every node is on
  // the trunk's axis or on the twig's.
  const double tilt = 50.0 * kPi / 180.0;
  const Vec3 twig{std::sin(tilt), 0, std::cos(tilt)};
  for (const SkeletonNode& n : s.nodes) {
    const Vec3 off = n.position - Vec3{0, 0, 5};
    const double to_twig = norm(off - twig * dot(off, twig));
    EXPECT_TRUE(distance_to_z_axis(n.position) < 0.05 || to_twig < 0.05)
        << "node off both axes at " << describe(n.position);
  }
  EXPECT_EQ(count_endpoints(s), 3u);
}

/// A T of radius 1 seen from its stem's base: the stem runs up the z axis to the bar at z = 0.
/// The last sections before the split hold rings of both arms joined over the bar's top;
/// their fitted circles are far too large, with centres that fall short of the junction, so
/// the raw split lies below it.
Skeleton t_from_its_stem() {
  Skeleton s;
  std::int32_t at = append_node(s, -1, {0, 0, -8}, 1.0);
  at = append_run(s, at, {0, 0, -8}, {0, 0, 1}, 0.25, 28, 1.0);  // up to z = -1
  for (int i = 1; i <= 5; ++i) at = append_node(s, at, {0, 0, -1.0 + 0.24 * i}, 1.0 + 0.25 * i);
  at = append_node(s, at, {0, -1.3, -1.7}, 3.3);
  at = append_node(s, at, {0, 0.2, -2.6}, 3.8);
  at = append_node(s, at, {0, 0, -2.8}, 4.1);
  const std::int32_t split = append_node(s, at, {0, -0.5, -2.6}, 4.2);
  for (const double side : {-1.0, 1.0}) {
    append_run(s, split, {side * 2.75, 0, 0}, {side, 0, 0}, 0.25, 24, 1.0);
  }
  return s;
}

TEST(PlaceBranchNodes, SplitShortOfTheJunctionMovesForwardOntoIt) {
  Skeleton s = t_from_its_stem();
  const Vec3 junction = place_and_find_the_junction(s);
  EXPECT_LT(norm(junction), 0.2) << describe(junction);
  // The inflated rings are gone: every node is on the stem's axis or the bar's, with a radius
  // near the tube's.
  for (const SkeletonNode& n : s.nodes) {
    const double to_bar = std::hypot(n.position.y, n.position.z);
    EXPECT_TRUE(distance_to_z_axis(n.position) < 0.05 || to_bar < 0.05)
        << "node off both axes at " << describe(n.position);
    EXPECT_LT(n.radius, 1.3);
  }
  EXPECT_EQ(count_endpoints(s), 3u);
}

/// A Y of radius 1 seen from one side, whose stem's chain leaves the axis from z = -4 up to the
/// split at z = 1.5 for scraps of the half-pipe's rims (radius 0.3, zig-zagging between
/// x = 0.9 and x = 0.3): the stem's line is fitted through the scraps, and neither they nor any
/// node of the real stem lie near it.
Skeleton y_whose_stem_ends_in_rim_scraps() {
  Skeleton s;
  std::int32_t at = append_node(s, -1, {0, 0, -12}, 1.0);
  at = append_run(s, at, {0, 0, -12}, {0, 0, 1}, 0.25, 32, 1.0);  // up to z = -4
  for (int i = 1; i <= 22; ++i) at = append_node(s, at, {i % 2 ? 0.9 : 0.3, 0, -4 + 0.25 * i}, 0.3);
  append_arms_at_45_degrees(s, at);
  return s;
}

TEST(PlaceBranchNodes, KeepsTheParentBeyondTheReachOfTheMergedZone) {
  Skeleton s = y_whose_stem_ends_in_rim_scraps();
  const Vec3 junction = place_and_find_the_junction(s);
  // The scraps may go, but the stem's nodes farther from the junction than a merged zone
  // reaches (2 crotch + 1 r = 3.8 r for these arms) stay: before, the whole stem was dropped
  // and its root joined the junction by one edge.
  std::size_t stem_nodes = 0;
  for (const SkeletonNode& n : s.nodes) {
    if (distance_to_z_axis(n.position) < 1e-9 && distance(n.position, junction) > 3.9) ++stem_nodes;
  }
  EXPECT_GE(stem_nodes, 25u) << "junction at " << describe(junction);
}

TEST(PlaceBranchNodes, CloseCascadeBecomesOneBranchNode) {
  // A three-way split seen over two levels 0.5 r apart: one branch node with three children.
  Skeleton s;
  std::int32_t at = append_node(s, -1, {0, 0, -8}, 1.0);
  at = append_run(s, at, {0, 0, -8}, {0, 0, 1}, 0.25, 32, 1.0);
  const std::int32_t first = at;
  const double c = std::cos(kPi / 4);
  append_run(s, first, Vec3{0, 0, 0} + Vec3{-c, 0, c} * 1.5, {-c, 0, c}, 0.25, 24, 1.0);
  const std::int32_t second = append_run(s, first, {0, 0, 0}, {0, 0, 1}, 0.25, 2, 1.0);
  append_run(s, second, Vec3{0, 0, 0} + Vec3{c, 0, c} * 1.5, {c, 0, c}, 0.25, 24, 1.0);
  append_run(s, second, {0, 0, 1.5}, {0, 0, 1}, 0.25, 24, 1.0);
  place_branch_nodes(s);
  const std::vector<std::size_t> branches = branch_nodes(s);
  ASSERT_EQ(branches.size(), 1u);
  EXPECT_EQ(count_endpoints(s), 4u);
}

/// A Y of radius 1 without a merged zone: the stem runs up the z axis to the junction at the
/// origin, the arms leave it at +-45 degrees, and the branch node sits where barycenters off the
/// axes put it: the chains were moved onto the axes after it was placed.
Skeleton y_with_branch_node_at(Vec3 branch) {
  Skeleton s;
  std::int32_t at = append_node(s, -1, {0, 0, -8}, 1.0);
  at = append_run(s, at, {0, 0, -8}, {0, 0, 1}, 0.25, 31, 1.0);  // up to z = -0.25
  at = append_node(s, at, branch, 1.2);
  const double c = std::cos(kPi / 4);
  for (const double side : {-1.0, 1.0}) append_run(s, at, {}, {side * c, 0, c}, 0.25, 24, 1.0);
  return s;
}

TEST(RepositionBranchNodes, MovesTheBranchNodeOntoTheMeetingOfTheAxes) {
  Skeleton s = y_with_branch_node_at({0.6, 0.4, 0.3});
  const Skeleton before = s;
  reposition_branch_nodes(s, std::vector<bool>(s.size(), true));
  const std::vector<std::size_t> branches = branch_nodes(s);
  ASSERT_EQ(branches.size(), 1u);
  EXPECT_LT(norm(s.nodes[branches[0]].position), 0.05) << describe(s.nodes[branches[0]].position);
  // Nothing else changes: no node merged or dropped, the other nodes and every radius stay.
  ASSERT_EQ(s.size(), before.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.nodes[i].parent, before.nodes[i].parent);
    EXPECT_EQ(s.nodes[i].radius, before.nodes[i].radius);
    if (i != branches[0]) {
      EXPECT_EQ(s.nodes[i].position, before.nodes[i].position);
    }
  }
}

TEST(RepositionBranchNodes, LeavesABranchNodeOnTheJunctionWhereItIs) {
  Skeleton s = y_with_branch_node_at({0, 0, 0});
  reposition_branch_nodes(s, std::vector<bool>(s.size(), true));
  EXPECT_LT(norm(s.nodes[branch_nodes(s)[0]].position), 1e-9);
}

TEST(RepositionBranchNodes, LeavesABranchNodeWhoseBranchesDidNotMove) {
  // Only the nodes far out on the arms moved: the lines are fitted through the unmoved ones
  // near the branch node, which would say what place_branch_nodes said from them.
  Skeleton s = y_with_branch_node_at({0.6, 0.4, 0.3});
  std::vector<bool> moved(s.size(), false);
  moved[s.size() - 1] = true;
  reposition_branch_nodes(s, moved);
  EXPECT_EQ(s.nodes[branch_nodes(s)[0]].position, (Vec3{0.6, 0.4, 0.3}));
  // Any moved node among those the lines go through lets it move.
  moved[33] = true;  // the first node of the first arm
  reposition_branch_nodes(s, moved);
  EXPECT_LT(norm(s.nodes[branch_nodes(s)[0]].position), 0.05);
}

TEST(RepositionBranchNodes, StraightensTheNodesBeforeTheFirstMovedOneOfEachBranch) {
  // The first three nodes of the first arm are scraps 0.4 r off its axis; its nodes from the
  // fourth on, and every other node but the branch node, moved onto their axes.
  Skeleton s = y_with_branch_node_at({0.6, 0.4, 0.3});
  const std::size_t arm = 33;  // the first arm's first node
  for (std::size_t k = arm; k < arm + 3; ++k) s.nodes[k].position.y += 0.4;
  std::vector<bool> moved(s.size(), true);
  moved[branch_nodes(s)[0]] = false;
  for (std::size_t k = arm; k < arm + 3; ++k) moved[k] = false;
  reposition_branch_nodes(s, moved);
  // The scraps pull the arm's line, and the junction with it, a little off (0.09 r); they end
  // on the segment from wherever it is to the arm's first node on the axis.
  const Vec3 junction = s.nodes[branch_nodes(s)[0]].position;
  EXPECT_LT(norm(junction), 0.15) << describe(junction);
  const Vec3 first_moved = s.nodes[arm + 3].position;
  for (std::size_t k = arm; k < arm + 3; ++k) {
    const Vec3 p = s.nodes[k].position;
    const Vec3 along = (first_moved - junction) / norm(first_moved - junction);
    const Vec3 off = p - junction;
    EXPECT_LT(norm(off - along * dot(off, along)), 1e-9) << describe(p);
  }
}

TEST(RepositionBranchNodes, LeavesScrapsFartherThanFiveRadiiFromTheFirstMovedNode) {
  // The first moved node of the arm lies 6 r along it: too far to say where the axis runs.
  Skeleton s = y_with_branch_node_at({0, 0, 0});
  const std::size_t arm = 33;
  std::vector<bool> moved(s.size(), true);
  moved[branch_nodes(s)[0]] = false;
  for (std::size_t k = arm; k < arm + 24; ++k) moved[k] = false;
  for (std::size_t k = arm; k < arm + 23; ++k) s.nodes[k].position.y += 0.4;
  const Skeleton before = s;
  reposition_branch_nodes(s, moved);
  for (std::size_t k = arm; k < arm + 23; ++k)
    EXPECT_EQ(s.nodes[k].position, before.nodes[k].position) << k;
}

TEST(RepositionBranchNodes, LeavesRootsAndSkeletonsWithoutBranchesAlone) {
  // A root with two children has no parent branch to meet: it stays, as in place_branch_nodes.
  Skeleton s;
  const std::int32_t root = append_node(s, -1, {0.5, 0, 0}, 1.0);
  append_run(s, root, {}, {1, 0, 0}, 0.25, 12, 1.0);
  append_run(s, root, {}, {0, 1, 0}, 0.25, 12, 1.0);
  const Skeleton before = s;
  reposition_branch_nodes(s, std::vector<bool>(s.size(), true));
  EXPECT_EQ(s.nodes[0].position, before.nodes[0].position);
  Skeleton empty;
  reposition_branch_nodes(empty, {});
  EXPECT_EQ(empty.size(), 0u);
}

}  // namespace
}  // namespace geoskel
