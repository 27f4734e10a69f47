#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "geoskel/refine_skeleton.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {
namespace {

/// Node i at (i, 0, 0) with radius i + 1 and the given parent, so kept nodes can be identified.
Skeleton from_parents(const std::vector<std::int32_t>& parents) {
  Skeleton s;
  for (std::size_t i = 0; i < parents.size(); ++i) {
    SkeletonNode node;
    node.position = {static_cast<double>(i), 0.0, 0.0};
    node.radius = static_cast<double>(i) + 1.0;
    node.parent = parents[i];
    node.level = static_cast<std::int32_t>(10 + i);
    s.nodes.push_back(node);
  }
  return s;
}

std::vector<double> xs(const Skeleton& s) {
  std::vector<double> out;
  for (const SkeletonNode& n : s.nodes) out.push_back(n.position.x);
  return out;
}

std::vector<std::int32_t> parents(const Skeleton& s) {
  std::vector<std::int32_t> out;
  for (const SkeletonNode& n : s.nodes) out.push_back(n.parent);
  return out;
}

TEST(KeepNodes, ChildrenHangFromTheNearestKeptAncestor) {
  // 0 - 1 - 2 - 3 and 1 - 4 - 5; keep 0, 3, 4, 5.
  Skeleton s = from_parents({-1, 0, 1, 2, 1, 4});
  const std::vector<std::int32_t> remap = keep_nodes(s, {true, false, false, true, true, true});
  EXPECT_EQ(xs(s), (std::vector<double>{0, 3, 4, 5}));
  EXPECT_EQ(parents(s), (std::vector<std::int32_t>{-1, 0, 0, 2}));
  EXPECT_EQ(remap, (std::vector<std::int32_t>{0, 0, 0, 1, 2, 3}));
  // The other fields travel with the node.
  EXPECT_EQ(s.nodes[1].radius, 4.0);
  EXPECT_EQ(s.nodes[1].level, 13);
}

TEST(KeepNodes, KeepAllIsIdentity) {
  Skeleton s = from_parents({-1, 0, 1, 1, -1, 4});
  const Skeleton before = s;
  const std::vector<std::int32_t> remap = keep_nodes(s, std::vector<bool>(6, true));
  EXPECT_EQ(remap, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(parents(s), parents(before));
  EXPECT_EQ(xs(s), xs(before));
}

TEST(KeepNodes, RemovedRootLeavesChildrenAsRoots) {
  // 0 - 1 - 2 and 0 - 3: removing the root makes 1 and 3 roots; 0 maps to -1.
  Skeleton s = from_parents({-1, 0, 1, 0});
  const std::vector<std::int32_t> remap = keep_nodes(s, {false, true, true, true});
  EXPECT_EQ(remap, (std::vector<std::int32_t>{-1, 0, 1, 2}));
  EXPECT_EQ(parents(s), (std::vector<std::int32_t>{-1, 0, -1}));
  EXPECT_EQ(xs(s), (std::vector<double>{1, 2, 3}));
}

TEST(KeepNodes, RemovedChainWithoutKeptAncestor) {
  // 0 - 1 - 2 - 3, keep only 3: the removed 0..2 have no kept ancestor.
  Skeleton s = from_parents({-1, 0, 1, 2});
  const std::vector<std::int32_t> remap = keep_nodes(s, {false, false, false, true});
  EXPECT_EQ(remap, (std::vector<std::int32_t>{-1, -1, -1, 0}));
  EXPECT_EQ(parents(s), (std::vector<std::int32_t>{-1}));
}

TEST(KeepNodes, LongRemovedRunsAndSeveralTrees) {
  // Tree A: 0 - 1 - 2 - 3 - 4 - 5, keep 0, 5 (4 removed in a row). Tree B: 6 - 7 - 8, keep 8.
  Skeleton s = from_parents({-1, 0, 1, 2, 3, 4, -1, 6, 7});
  const std::vector<std::int32_t> remap =
      keep_nodes(s, {true, false, false, false, false, true, false, false, true});
  EXPECT_EQ(remap, (std::vector<std::int32_t>{0, 0, 0, 0, 0, 1, -1, -1, 2}));
  EXPECT_EQ(parents(s), (std::vector<std::int32_t>{-1, 0, -1}));
  EXPECT_EQ(xs(s), (std::vector<double>{0, 5, 8}));
}

TEST(KeepNodes, ParentsAfterChildrenAreResolved) {
  // Node 0's parent is 2 and 1's parent is 0: removing 0 hangs 1 from 2.
  Skeleton s = from_parents({2, 0, -1, 1});
  const std::vector<std::int32_t> remap = keep_nodes(s, {false, true, true, true});
  EXPECT_EQ(remap, (std::vector<std::int32_t>{1, 0, 1, 2}));
  EXPECT_EQ(parents(s), (std::vector<std::int32_t>{1, -1, 0}));
}

TEST(KeepNodes, RemoveEverything) {
  Skeleton s = from_parents({-1, 0, 0});
  EXPECT_EQ(keep_nodes(s, {false, false, false}), (std::vector<std::int32_t>{-1, -1, -1}));
  EXPECT_TRUE(s.empty());
  Skeleton empty;
  EXPECT_TRUE(keep_nodes(empty, {}).empty());
}

}  // namespace
}  // namespace geoskel
