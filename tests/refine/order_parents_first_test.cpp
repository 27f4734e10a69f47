#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "geoskel/refine_skeleton.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {
namespace {

/// Node i at (i, 0, 0) with the given parent.
Skeleton from_parents(const std::vector<std::int32_t>& parents) {
  Skeleton s;
  for (std::size_t i = 0; i < parents.size(); ++i) {
    SkeletonNode node;
    node.position = {static_cast<double>(i), 0.0, 0.0};
    node.radius = 0.5 * static_cast<double>(i);
    node.parent = parents[i];
    s.nodes.push_back(node);
  }
  return s;
}

/// Checks that `after` is `before` renumbered by `remap`: a permutation, parents first, with
/// every node's data and parent link carried over.
void expect_valid_reordering(const Skeleton& before, const Skeleton& after,
                             const std::vector<std::int32_t>& remap) {
  ASSERT_EQ(after.size(), before.size());
  ASSERT_EQ(remap.size(), before.size());
  std::vector<std::int32_t> sorted = remap;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    ASSERT_EQ(sorted[i], static_cast<std::int32_t>(i)) << "remap is not a permutation";
  }
  for (std::size_t i = 0; i < before.size(); ++i) {
    const SkeletonNode& moved = after.nodes[static_cast<std::size_t>(remap[i])];
    EXPECT_EQ(moved.position, before.nodes[i].position);
    EXPECT_EQ(moved.radius, before.nodes[i].radius);
    const std::int32_t old_parent = before.nodes[i].parent;
    EXPECT_EQ(moved.parent, old_parent < 0 ? -1 : remap[static_cast<std::size_t>(old_parent)]);
  }
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_LT(after.nodes[i].parent, static_cast<std::int32_t>(i)) << i;
  }
}

TEST(OrderParentsFirst, BreadthFirstFromRootsInOldOrder) {
  // Old: 0 <- 3 (0's parent is 3), 1 root, 2 <- 1, 3 <- 1, 4 <- 0, 5 root.
  // Breadth first from root 1: 1, its children 2, 3, then 3's child 0, then 0's child 4;
  // then root 5.
  Skeleton s = from_parents({3, -1, 1, 1, 0, -1});
  const Skeleton before = s;
  const std::vector<std::int32_t> remap = order_parents_first(s);
  EXPECT_EQ(remap, (std::vector<std::int32_t>{3, 0, 1, 2, 4, 5}));
  EXPECT_EQ(s.nodes[0].position.x, 1.0);
  EXPECT_EQ(s.nodes[3].position.x, 0.0);
  EXPECT_EQ(s.nodes[3].parent, 2);
  expect_valid_reordering(before, s, remap);
}

TEST(OrderParentsFirst, AlreadyOrderedBreadthFirstIsUnchanged) {
  Skeleton s = from_parents({-1, 0, 0, 1, 1, 2, -1, 6});
  const std::vector<std::int32_t> remap = order_parents_first(s);
  EXPECT_EQ(remap, (std::vector<std::int32_t>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(OrderParentsFirst, DepthFirstChainBecomesBreadthFirst) {
  // 0 - 1 - 2 and 0 - 3: breadth first puts 3 before 2.
  Skeleton s = from_parents({-1, 0, 1, 0});
  const Skeleton before = s;
  const std::vector<std::int32_t> remap = order_parents_first(s);
  EXPECT_EQ(remap, (std::vector<std::int32_t>{0, 1, 3, 2}));
  expect_valid_reordering(before, s, remap);
}

TEST(OrderParentsFirst, RandomForestsArePermutedConsistently) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    // A random forest, built parents first, then shuffled.
    const std::size_t n = 1 + static_cast<std::size_t>(rng() % 60);
    std::vector<std::int32_t> parent(n, -1);
    for (std::size_t i = 1; i < n; ++i) {
      parent[i] = rng() % 5 == 0 ? -1 : static_cast<std::int32_t>(rng() % i);
    }
    std::vector<std::size_t> perm(n);
    for (std::size_t i = 0; i < n; ++i) perm[i] = i;
    std::shuffle(perm.begin(), perm.end(), rng);
    std::vector<std::int32_t> shuffled(n);
    for (std::size_t i = 0; i < n; ++i) {
      shuffled[perm[i]] = parent[i] < 0 ? -1 : static_cast<std::int32_t>(perm[parent[i]]);
    }
    Skeleton s = from_parents(shuffled);
    const Skeleton before = s;
    const std::vector<std::int32_t> remap = order_parents_first(s);
    expect_valid_reordering(before, s, remap);
    EXPECT_EQ(count_roots(s), count_roots(before));
  }
}

TEST(OrderParentsFirst, Empty) {
  Skeleton s;
  EXPECT_TRUE(order_parents_first(s).empty());
  EXPECT_TRUE(s.empty());
}

}  // namespace
}  // namespace geoskel
