#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/refine_skeleton.hpp"

namespace geoskel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 0.2;  // between levels, along the tube
constexpr int kRingPoints = 64;

/// A skeleton with the cloud its sections came from: each point's node and level.
struct Scene {
  Skeleton skeleton;
  PointCloud cloud;
  std::vector<std::int32_t> node;
  std::vector<std::int32_t> level;

  std::int32_t add_node(Vec3 position, double radius, std::int32_t parent, int lvl) {
    skeleton.nodes.push_back({position, radius, parent, lvl, 0});
    return static_cast<std::int32_t>(skeleton.size() - 1);
  }
  void add_point(Vec3 p, std::int32_t owner, int lvl) {
    cloud.points.push_back(p);
    node.push_back(owner);
    level.push_back(lvl);
  }
  /// merge_hole_arcs on the scene, with the cloud's 8-nearest-neighbour graph.
  std::vector<std::int32_t> merge() {
    const NeighborhoodGraph graph = build_neighborhood_graph(cloud, 8, 8, 8, 0.0, false);
    return merge_hole_arcs(skeleton, cloud, graph, node, level);
  }
};

Vec3 centroid(const std::vector<Vec3>& points) {
  Vec3 sum;
  for (const Vec3& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

/// The ring of radius 1 around the z axis at height z, from angle `from` to `to`.
std::vector<Vec3> arc(double z, double from, double to, int ring_points = kRingPoints) {
  std::vector<Vec3> out;
  for (int k = 0; k < ring_points; ++k) {
    const double a = 2.0 * kPi * k / ring_points;
    if (a >= from && a < to) out.push_back({std::cos(a), std::sin(a), z});
  }
  return out;
}

/// Whole rings of radius 1 around the z axis, one node each on the axis, from level `lvl` up
/// to height `top`, chained from `parent`; returns the last node and leaves `lvl` past it.
std::int32_t add_whole_rings(Scene& s, std::int32_t parent, int& lvl, double top,
                             int ring_points = kRingPoints) {
  for (; lvl * kStep <= top + 1e-9; ++lvl) {
    const double z = lvl * kStep;
    parent = s.add_node({0, 0, z}, 1.0, parent, lvl);
    for (const Vec3& p : arc(z, 0.0, 2.0 * kPi, ring_points)) s.add_point(p, parent, lvl);
  }
  return parent;
}

/// A tube of radius 1 up the z axis, levels every kStep from z = 0, with holes between z = 3
/// and z = 5 that cut each ring into the arcs [0, 4) and [4, 2 pi) radians: the tree has a
/// branch node at z = 3, a leaf for the small arc that ends at z = 5, and the big arc's chain
/// that runs on as the whole ring up to z = 10. Each arc's node sits at its barycenter.
Scene ring_cut_by_holes(int ring_points = kRingPoints) {
  Scene s;
  int lvl = 0;
  const std::int32_t branch = add_whole_rings(s, -1, lvl, 3.0, ring_points);
  std::int32_t small = branch;
  std::int32_t big = branch;
  for (; lvl * kStep <= 5.0 + 1e-9; ++lvl) {
    const double z = lvl * kStep;
    const std::vector<Vec3> a = arc(z, 0.0, 4.0, ring_points);
    const std::vector<Vec3> b = arc(z, 4.0, 2.0 * kPi, ring_points);
    small = s.add_node(centroid(a), 0.5, small, lvl);
    for (const Vec3& p : a) s.add_point(p, small, lvl);
    big = s.add_node(centroid(b), 0.6, big, lvl);
    for (const Vec3& p : b) s.add_point(p, big, lvl);
  }
  add_whole_rings(s, big, lvl, 10.0, ring_points);
  return s;
}

std::size_t branch_node_count(const Skeleton& s) {
  std::vector<int> children(s.size(), 0);
  for (const SkeletonNode& n : s.nodes) {
    if (n.parent >= 0) ++children[static_cast<std::size_t>(n.parent)];
  }
  std::size_t count = 0;
  for (int c : children) count += c >= 2 ? 1 : 0;
  return count;
}

TEST(MergeHoleArcs, ArcsOfARingCutByHolesBecomeOneChainOnTheAxis) {
  Scene s = ring_cut_by_holes();
  ASSERT_EQ(branch_node_count(s.skeleton), 1u);
  const std::size_t before = s.skeleton.size();
  const std::vector<std::int32_t> map = s.merge();
  EXPECT_EQ(branch_node_count(s.skeleton), 0u);
  EXPECT_EQ(s.skeleton.size(), before - 10);  // the small arc's 10 nodes
  ASSERT_EQ(map.size(), before);
  // Every node is on the axis again, with the tube's radius where the arcs were.
  for (const SkeletonNode& n : s.skeleton.nodes) {
    EXPECT_LT(std::hypot(n.position.x, n.position.y), 0.05) << n.position.z;
    EXPECT_NEAR(n.radius, 1.0, 0.05) << n.position.z;
  }
  // The small arc's points now belong to the joined section of their own level.
  for (std::size_t v = 0; v < s.cloud.size(); ++v) {
    const std::int32_t now = map[static_cast<std::size_t>(s.node[v])];
    ASSERT_GE(now, 0);
    EXPECT_EQ(s.skeleton.nodes[static_cast<std::size_t>(now)].level, s.level[v]) << v;
  }
}

/// A Y: a tube of radius 1 up to z = 3, then two arms of radius 0.7 leaving at +-30 degrees
/// from the vertical, one 3 long (a leaf), the other 8.
Scene real_fork() {
  Scene s;
  int lvl = 0;
  const std::int32_t branch = add_whole_rings(s, -1, lvl, 3.0);
  const int first_arm_level = lvl;
  for (const auto& [side, length] : {std::pair{1.0, 3.0}, std::pair{-1.0, 8.0}}) {
    const Vec3 axis{side * std::sin(kPi / 6), 0.0, std::cos(kPi / 6)};
    const Vec3 across{std::cos(kPi / 6), 0.0, -side * std::sin(kPi / 6)};
    const Vec3 base{0, 0, 3.0};
    std::int32_t arm = branch;
    for (int k = 1; k * kStep <= length + 1e-9; ++k) {
      const Vec3 centre = base + axis * (k * kStep);
      const int arm_level = first_arm_level + k - 1;
      arm = s.add_node(centre, 0.7, arm, arm_level);
      for (int j = 0; j < kRingPoints; ++j) {
        const double a = 2.0 * kPi * j / kRingPoints;
        s.add_point(centre + across * (0.7 * std::cos(a)) + Vec3{0, 0.7 * std::sin(a), 0}, arm,
                    arm_level);
      }
    }
  }
  return s;
}

TEST(MergeHoleArcs, TheArmsOfARealForkStay) {
  Scene s = real_fork();
  const Skeleton before = s.skeleton;
  s.merge();
  ASSERT_EQ(s.skeleton.size(), before.size());
  EXPECT_EQ(branch_node_count(s.skeleton), 1u);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(s.skeleton.nodes[i].position, before.nodes[i].position) << i;
  }
}

TEST(MergeHoleArcs, PointsOfAnotherComponentCloseNoRing) {
  // The big arc's points in the hole belong to a second component's chain instead (levels
  // count from each component's first, so its levels have the same numbers): the small arc's
  // ring is then closed only by another component's points, which says nothing of its tube.
  Scene s = ring_cut_by_holes();
  const std::size_t tree_nodes = s.skeleton.size();
  std::vector<std::int32_t> copy_of(tree_nodes, -1);
  std::int32_t previous = -1;
  for (std::size_t i = 0; i < tree_nodes; ++i) {
    const SkeletonNode n = s.skeleton.nodes[i];
    const bool in_hole = n.position.z > 3.0 + 1e-9 && n.position.z <= 5.0 + 1e-9;
    if (!in_hole || std::atan2(n.position.y, n.position.x) >= 0.0) continue;  // the big arc
    previous = s.add_node(n.position, n.radius, previous, n.level);
    s.skeleton.nodes.back().component = 1;
    copy_of[i] = previous;
  }
  ASSERT_EQ(s.skeleton.size(), tree_nodes + 10);
  for (std::int32_t& owner : s.node) {
    if (owner >= 0 && static_cast<std::size_t>(owner) < tree_nodes && copy_of[owner] >= 0)
      owner = copy_of[static_cast<std::size_t>(owner)];
  }
  const std::size_t before = s.skeleton.size();
  s.merge();
  EXPECT_EQ(s.skeleton.size(), before);
  EXPECT_EQ(branch_node_count(s.skeleton), 1u);
}

TEST(MergeHoleArcs, LabelsOfAnotherSizeChangeNothing) {
  Scene s = ring_cut_by_holes();
  const std::size_t before = s.skeleton.size();
  s.level.pop_back();
  const std::vector<std::int32_t> map = s.merge();
  EXPECT_EQ(s.skeleton.size(), before);
  for (std::size_t i = 0; i < map.size(); ++i) EXPECT_EQ(map[i], static_cast<std::int32_t>(i));
}

TEST(MergeHoleArcs, ACloudTooSparseForTheTubeIsLeftAlone) {
  // 12 points a ring: the graph's edges are half a radius long, and a level's points beside a
  // twig could as well be its neighbour's.
  Scene s = ring_cut_by_holes(12);
  const std::size_t before = s.skeleton.size();
  s.merge();
  EXPECT_EQ(s.skeleton.size(), before);
  EXPECT_EQ(branch_node_count(s.skeleton), 1u);
}

}  // namespace
}  // namespace geoskel
