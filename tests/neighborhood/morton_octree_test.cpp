#include "neighborhood/morton_octree.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "support/deterministic_random.hpp"

namespace geoskel::detail {
namespace {

bool contains(const FloatBox& box, float x, float y, float z) {
  return box.low[0] <= x && x <= box.high[0] && box.low[1] <= y && y <= box.high[1] &&
         box.low[2] <= z && z <= box.high[2];
}

TEST(MortonOctree, LeavesPartitionThePointsInOrderAndBoxesHoldTheirPoints) {
  test::DeterministicRandom random(4);
  std::vector<Vec3> points;
  for (int i = 0; i < 5000; ++i) points.push_back({random.uniform(), 3.0 * random.uniform(), 0.5});
  for (int i = 0; i < 100; ++i) points.push_back({0.25, 0.25, 0.5});  // one cell of duplicates
  const MortonOctree tree = build_morton_octree(points, 16);
  ASSERT_EQ(tree.size(), points.size());
  std::vector<std::uint32_t> sorted = tree.order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);  // a permutation

  std::uint32_t next = 0;
  bool duplicates_leaf = false;
  for (std::uint32_t index : tree.leaves) {
    const MortonOctree::Node& leaf = tree.nodes[index];
    EXPECT_EQ(leaf.child_count, 0u);
    EXPECT_EQ(leaf.begin, next);  // leaves follow each other along the curve
    next = leaf.end;
    if (leaf.end - leaf.begin > 16) duplicates_leaf = true;  // only where a cell cannot split
    for (std::uint32_t k = leaf.begin; k < leaf.end; ++k)
      EXPECT_TRUE(contains(leaf.box, tree.x[k], tree.y[k], tree.z[k]));
  }
  EXPECT_EQ(next, points.size());
  EXPECT_TRUE(duplicates_leaf);
  for (const MortonOctree::Node& node : tree.nodes) {
    for (std::uint32_t c = 0; c < node.child_count; ++c) {
      const MortonOctree::Node& child = tree.nodes[node.first_child + c];
      EXPECT_GE(child.begin, node.begin);
      EXPECT_LE(child.end, node.end);
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_LE(node.box.low[axis], child.box.low[axis]);
        EXPECT_GE(node.box.high[axis], child.box.high[axis]);
      }
    }
  }
}

TEST(MortonOctree, BoxDistanceNeverExceedsPointDistance) {
  const FloatBox box{{0.1F, 0.2F, 0.3F}, {0.4F, 0.9F, 0.35F}};
  const FloatBox other{{1.0F, -1.0F, 0.3F}, {2.0F, 0.0F, 0.31F}};
  test::DeterministicRandom random(8);
  for (int i = 0; i < 1000; ++i) {
    const auto px = static_cast<float>(random.uniform(-2.0, 3.0));
    const auto py = static_cast<float>(random.uniform(-2.0, 3.0));
    const auto pz = static_cast<float>(random.uniform(-2.0, 3.0));
    const auto qx = static_cast<float>(random.uniform(0.1, 0.4));
    const auto qy = static_cast<float>(random.uniform(0.2, 0.9));
    const auto qz = static_cast<float>(random.uniform(0.3, 0.35));
    const float dx = qx - px;
    const float dy = qy - py;
    const float dz = qz - pz;
    EXPECT_LE(squared_distance(box, px, py, pz), dx * dx + dy * dy + dz * dz);
  }
  EXPECT_EQ(squared_distance(box, 0.2F, 0.5F, 0.32F), 0.0F);
  EXPECT_FLOAT_EQ(squared_distance(box, other), 0.6F * 0.6F + 0.2F * 0.2F);
}

TEST(MortonOctree, EmptyAndSinglePointClouds) {
  EXPECT_TRUE(build_morton_octree({}, 8).leaves.empty());
  const std::vector<Vec3> one{{1.0, 2.0, 3.0}};
  const MortonOctree tree = build_morton_octree(one, 8);
  ASSERT_EQ(tree.leaves.size(), 1u);
  EXPECT_EQ(tree.nodes[tree.leaves[0]].end, 1u);
}

}  // namespace
}  // namespace geoskel::detail
