#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "geoskel/refine_skeleton.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {
namespace {

SkeletonNode node(Vec3 position, std::int32_t parent, double radius = 1.0) {
  SkeletonNode n;
  n.position = position;
  n.parent = parent;
  n.radius = radius;
  return n;
}

/// A chain of `length` nodes along x (x = 0, 1, ...), radius `radius`, node 0 the root.
Skeleton chain(int length, double radius = 1.0) {
  Skeleton s;
  for (int i = 0; i < length; ++i) s.nodes.push_back(node({1.0 * i, 0.0, 0.0}, i - 1, radius));
  return s;
}

std::vector<std::int32_t> identity(std::size_t n) {
  std::vector<std::int32_t> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::int32_t>(i);
  return out;
}

TEST(PruneSpurs, ShortSpurAtABranchNodeIsRemoved) {
  Skeleton s = chain(10);
  s.nodes.push_back(node({5.0, 1.0, 0.0}, 5));  // a spur of length 1 < 2 x radius 1
  const Skeleton before = s;
  const std::vector<std::int32_t> remap = prune_spurs(s, 2.0);
  ASSERT_EQ(s.size(), 10u);
  std::vector<std::int32_t> expected = identity(10);
  expected.push_back(5);
  EXPECT_EQ(remap, expected);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(s.nodes[i].position, before.nodes[i].position);
    EXPECT_EQ(s.nodes[i].parent, before.nodes[i].parent);
  }
  EXPECT_EQ(count_branch_nodes(s), 0u);
  EXPECT_EQ(count_endpoints(s), 2u);
}

TEST(PruneSpurs, SpurInTheMiddleOfTheListKeepsRelativeOrder) {
  // Nodes: 0..5 chain, 6 a spur from 5, 7..9 continue the chain from 5.
  Skeleton s = chain(6);
  s.nodes.push_back(node({5.0, 0.5, 0.0}, 5));
  s.nodes.push_back(node({6.0, 0.0, 0.0}, 5));
  s.nodes.push_back(node({7.0, 0.0, 0.0}, 7));
  s.nodes.push_back(node({8.0, 0.0, 0.0}, 8));
  const std::vector<std::int32_t> remap = prune_spurs(s, 2.0);
  EXPECT_EQ(remap, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 5, 5, 6, 7, 8}));
  ASSERT_EQ(s.size(), 9u);
  EXPECT_EQ(s.nodes[6].position, (Vec3{6.0, 0.0, 0.0}));
  EXPECT_EQ(s.nodes[6].parent, 5);
  EXPECT_EQ(s.nodes[7].parent, 6);
  EXPECT_EQ(s.nodes[8].parent, 7);
}

TEST(PruneSpurs, LongSpurStays) {
  Skeleton s = chain(10);
  s.nodes.push_back(node({5.0, 1.5, 0.0}, 5));
  s.nodes.push_back(node({5.0, 2.5, 0.0}, 10));  // spur length 2.5 >= 2
  const std::vector<std::int32_t> remap = prune_spurs(s, 2.0);
  EXPECT_EQ(s.size(), 12u);
  EXPECT_EQ(remap, identity(12));
  EXPECT_EQ(count_branch_nodes(s), 1u);
}

TEST(PruneSpurs, ThresholdScalesWithTheTubeRadius) {
  // The same spur of length 2.5 goes when the tube's radius is 1.5 (threshold 3).
  Skeleton s = chain(10, 1.5);
  s.nodes.push_back(node({5.0, 1.5, 0.0}, 5));
  s.nodes.push_back(node({5.0, 2.5, 0.0}, 10));
  const std::vector<std::int32_t> remap = prune_spurs(s, 2.0);
  EXPECT_EQ(s.size(), 10u);
  EXPECT_EQ(remap[10], 5);
  EXPECT_EQ(remap[11], 5);
  // And stays with a threshold of 1 radius (1.5 < 2.5).
  Skeleton t = chain(10, 1.5);
  t.nodes.push_back(node({5.0, 1.5, 0.0}, 5));
  t.nodes.push_back(node({5.0, 2.5, 0.0}, 10));
  prune_spurs(t, 1.0);
  EXPECT_EQ(t.size(), 12u);
}

TEST(PruneSpurs, AWideMergedBranchNodeDoesNotInflateTheThreshold) {
  // A branch node found where a level set splits is a merged ring, here twice the tube's
  // radius: the branch of length 2.5 leaving it is measured against the tube (threshold 2).
  Skeleton s = chain(10);
  s.nodes[5].radius = 2.0;
  s.nodes.push_back(node({5.0, 1.5, 0.0}, 5));
  s.nodes.push_back(node({5.0, 2.5, 0.0}, 10));
  prune_spurs(s, 2.0);
  EXPECT_EQ(s.size(), 12u);
}

TEST(PruneSpurs, ARingGrownFromAThinBranchDoesNotInflateTheThreshold) {
  // A front that comes down a thin branch (radius 0.25) onto a thick tube (radius 1) reaches it
  // as a ring that grows around it: the last sections and the split are far wider than either
  // tube. The two halves of the thick tube (lengths 5 and 7) are branches, not spurs.
  Skeleton s = chain(10, 0.25);
  for (std::size_t i = 4; i < 10; ++i) s.nodes[i].radius = 0.75 * static_cast<double>(i - 3);
  // Half up, half down the thick tube, which runs along y through the split at node 9.
  for (int i = 1; i <= 5; ++i) s.nodes.push_back(node({9.0, 1.0 * i, 0.0}, i == 1 ? 9 : 9 + i - 1));
  for (int i = 1; i <= 7; ++i) {
    s.nodes.push_back(node({9.0, -1.0 * i, 0.0}, i == 1 ? 9 : 14 + i - 1));
  }
  const std::size_t before = s.size();
  prune_spurs(s, 2.0);
  EXPECT_EQ(s.size(), before);
  EXPECT_EQ(count_endpoints(s), 3u);
}

TEST(PruneSpurs, ForkOfShortTipsKeepsTheLongest) {
  // Chain 0..5, then two short tips from 5: 6 (length 1.118) and 7 (length 1.281).
  Skeleton s = chain(6);
  s.nodes.push_back(node({6.0, 0.5, 0.0}, 5));
  s.nodes.push_back(node({6.0, -0.8, 0.0}, 5));
  const std::vector<std::int32_t> remap = prune_spurs(s, 2.0);
  ASSERT_EQ(s.size(), 7u);
  EXPECT_EQ(remap, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 5, 5, 6}));
  EXPECT_EQ(s.nodes[6].position, (Vec3{6.0, -0.8, 0.0}));
  EXPECT_EQ(s.nodes[6].parent, 5);
  // Equal lengths: the first is kept.
  Skeleton t = chain(6);
  t.nodes.push_back(node({6.0, 0.5, 0.0}, 5));
  t.nodes.push_back(node({6.0, -0.5, 0.0}, 5));
  EXPECT_EQ(prune_spurs(t, 2.0), (std::vector<std::int32_t>{0, 1, 2, 3, 4, 5, 6, 5}));
  EXPECT_EQ(t.nodes[6].position, (Vec3{6.0, 0.5, 0.0}));
}

TEST(PruneSpurs, ZeroLengthKeepsEverything) {
  Skeleton s = chain(10);
  s.nodes.push_back(node({5.0, 0.1, 0.0}, 5));
  s.nodes.push_back(node({6.0, 0.1, 0.0}, 6));
  const Skeleton before = s;
  EXPECT_EQ(prune_spurs(s, 0.0), identity(12));
  ASSERT_EQ(s.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(s.nodes[i].parent, before.nodes[i].parent);
}

TEST(PruneSpurs, SpurOnASpurIsPrunedUntilStable) {
  // Chain 0..9; from node 5 a side node 10, which forks into two short tips 11 and 12.
  // Round 1 thins the fork at 10 to its longer tip (12); round 2 removes 10-12, now a plain
  // short leaf chain hanging from 5 (length 0.5 + 0.57 < 2).
  Skeleton s = chain(10);
  s.nodes.push_back(node({5.0, 0.5, 0.0}, 5));
  s.nodes.push_back(node({5.3, 0.8, 0.0}, 10));
  s.nodes.push_back(node({4.6, 0.9, 0.0}, 10));
  const std::vector<std::int32_t> remap = prune_spurs(s, 2.0);
  ASSERT_EQ(s.size(), 10u);
  std::vector<std::int32_t> expected = identity(10);
  expected.insert(expected.end(), {5, 5, 5});
  EXPECT_EQ(remap, expected);
  EXPECT_EQ(count_branch_nodes(s), 0u);
  EXPECT_EQ(count_endpoints(s), 2u);
}

TEST(PruneSpurs, WholeShortTreeIsNoSpur) {
  // A short tree without a branch node (a chain from a root) is never pruned, nor a lone node.
  Skeleton s = chain(2, 5.0);
  s.nodes.push_back(node({9.0, 9.0, 9.0}, -1));
  EXPECT_EQ(prune_spurs(s, 2.0), identity(3));
  EXPECT_EQ(s.size(), 3u);
}

TEST(PruneSpurs, YKeepsBothLongArmsAndDropsNoise) {
  // Stem 0..5 along x, arms of 5 nodes each from node 5 at +-y, and a 1-node spur from arm 1.
  Skeleton s = chain(6);
  for (int i = 1; i <= 5; ++i) s.nodes.push_back(node({5.0 + i, 1.0 * i, 0.0}, i == 1 ? 5 : 4 + i));
  for (int i = 1; i <= 5; ++i) {
    s.nodes.push_back(node({5.0 + i, -1.0 * i, 0.0}, i == 1 ? 5 : 9 + i));
  }
  s.nodes.push_back(node({7.0, 2.5, 0.0}, 7));  // node 16, spur from node 7 (arm 1, i = 2)
  prune_spurs(s, 2.0);
  EXPECT_EQ(s.size(), 16u);
  EXPECT_EQ(count_branch_nodes(s), 1u);
  EXPECT_EQ(count_endpoints(s), 3u);
}

}  // namespace
}  // namespace geoskel
