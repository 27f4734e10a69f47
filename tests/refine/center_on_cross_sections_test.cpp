#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "geoskel/refine_skeleton.hpp"

namespace geoskel {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A tube of radius 1 around the z axis from z = 0 to 10, sampled on rings every 0.05 (64
/// points a ring, or only those facing +x for a tube seen from one side), and a chain of nodes
/// every 0.25 along it that sits `offset` off the axis in x (as the barycenters of oblique
/// sections do), with radius 1.3. Every point belongs to the node nearest along z.
struct OffsetTube {
  Skeleton skeleton;
  PointCloud cloud;
  std::vector<std::int32_t> vertex_node;
};

OffsetTube offset_tube(double offset, bool one_sided) {
  OffsetTube tube;
  constexpr double kStep = 0.25;
  constexpr int kNodes = 41;
  for (int i = 0; i < kNodes; ++i) {
    SkeletonNode node;
    node.position = {offset, 0.0, kStep * i};
    node.radius = 1.3;
    node.parent = i - 1;
    tube.skeleton.nodes.push_back(node);
  }
  for (int ring = 0; ring <= 200; ++ring) {
    const double z = 0.05 * ring;
    for (int k = 0; k < 64; ++k) {
      const double angle = 2.0 * kPi * k / 64.0;
      if (one_sided && std::cos(angle) < 0.0) continue;
      tube.cloud.points.push_back({std::cos(angle), std::sin(angle), z});
      tube.vertex_node.push_back(static_cast<std::int32_t>(std::lround(z / kStep)));
    }
  }
  return tube;
}

void expect_chain_on_the_axis(const Skeleton& skeleton, const std::vector<bool>& moved) {
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const Vec3 p = skeleton.nodes[i].position;
    // 1.5 radii (of 1.3) from either end of the chain the nodes stay where they were.
    if (p.z < 1.9 || p.z > 8.1) {
      EXPECT_FALSE(moved[i]) << "node " << i << " at z = " << p.z;
      continue;
    }
    if (p.z < 2.1 || p.z > 7.9) continue;
    EXPECT_TRUE(moved[i]) << "node " << i << " at z = " << p.z;
    EXPECT_LT(std::hypot(p.x, p.y), 0.02) << "node " << i << " at z = " << p.z;
    EXPECT_EQ(skeleton.nodes[i].radius, 1.3) << "node " << i;  // the radius stays
  }
}

TEST(CenterOnCrossSections, MovesAChainOffTheAxisOntoIt) {
  OffsetTube tube = offset_tube(0.6, false);
  const std::vector<bool> moved =
      center_on_cross_sections(tube.skeleton, tube.cloud, tube.vertex_node);
  expect_chain_on_the_axis(tube.skeleton, moved);
}

TEST(CenterOnCrossSections, FindsTheAxisOfATubeSeenFromOneSide) {
  // The barycenter of a half ring is 2 / pi off the axis, towards the scanner.
  OffsetTube tube = offset_tube(2.0 / kPi, true);
  const std::vector<bool> moved =
      center_on_cross_sections(tube.skeleton, tube.cloud, tube.vertex_node);
  expect_chain_on_the_axis(tube.skeleton, moved);
}

TEST(CenterOnCrossSections, LeavesANodeFartherFromTheAxisThanItMayMove) {
  // The axis is 1.5 node radii (of 1.3) from the nodes: farther than a node may move.
  OffsetTube tube = offset_tube(1.95, false);
  const Skeleton before = tube.skeleton;
  const std::vector<bool> moved =
      center_on_cross_sections(tube.skeleton, tube.cloud, tube.vertex_node);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_FALSE(moved[i]) << i;
    EXPECT_EQ(tube.skeleton.nodes[i].position, before.nodes[i].position) << i;
  }
}

TEST(CenterOnCrossSections, IgnoresLabelsOfTheWrongSize) {
  OffsetTube tube = offset_tube(0.6, false);
  tube.vertex_node.pop_back();
  const std::vector<bool> moved =
      center_on_cross_sections(tube.skeleton, tube.cloud, tube.vertex_node);
  for (const bool m : moved) EXPECT_FALSE(m);
}

}  // namespace
}  // namespace geoskel
