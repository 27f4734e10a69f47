#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "geoskel/branches.hpp"

namespace geoskel {
namespace {

/// A skeleton from a parent list, nodes one unit apart along x by index.
Skeleton from_parents(const std::vector<std::int32_t>& parents) {
  Skeleton skeleton;
  for (std::size_t i = 0; i < parents.size(); ++i) {
    SkeletonNode node;
    node.position = {static_cast<double>(i), 0.0, 0.0};
    node.parent = parents[i];
    skeleton.nodes.push_back(node);
  }
  return skeleton;
}

using Nodes = std::vector<std::uint32_t>;

TEST(SplitIntoBranches, YJunctionGivesStemAndTwoChildren) {
  const Skeleton y = from_parents({-1, 0, 1, 2, 3, 2, 5});
  const std::vector<Branch> branches = split_into_branches(y);
  ASSERT_EQ(branches.size(), 3u);
  EXPECT_EQ(branches[0].nodes, (Nodes{0, 1, 2}));
  EXPECT_EQ(branches[1].nodes, (Nodes{2, 3, 4}));
  EXPECT_EQ(branches[2].nodes, (Nodes{2, 5, 6}));
  EXPECT_EQ(branches[0].parent, -1);
  EXPECT_EQ(branches[1].parent, 0);
  EXPECT_EQ(branches[2].parent, 0);
  EXPECT_EQ(branches[0].order, 0u);
  EXPECT_EQ(branches[2].order, 1u);
}

TEST(SplitIntoBranches, RootInTheMiddleOfACurveJoinsBothSides) {
  const Skeleton line = from_parents({-1, 0, 1, 0, 3});
  const std::vector<Branch> branches = split_into_branches(line);
  ASSERT_EQ(branches.size(), 1u);
  EXPECT_EQ(branches[0].nodes, (Nodes{2, 1, 0, 3, 4}));
  EXPECT_DOUBLE_EQ(branch_length(line, branches[0]), 1 + 1 + 3 + 1);
}

TEST(SplitIntoBranches, BranchingOnTheFirstSideOfAMiddleRoot) {
  const Skeleton shape = from_parents({-1, 0, 1, 1, 0});
  const std::vector<Branch> branches = split_into_branches(shape);
  ASSERT_EQ(branches.size(), 3u);
  EXPECT_EQ(branches[0].nodes, (Nodes{1, 0, 4}));
  EXPECT_EQ(branches[1].nodes, (Nodes{1, 2}));
  EXPECT_EQ(branches[2].nodes, (Nodes{1, 3}));
  EXPECT_EQ(branches[1].parent, 0);
  EXPECT_EQ(branches[2].order, 1u);
}

TEST(SplitIntoBranches, RootWithThreeChildrenStartsThreeStems) {
  const std::vector<Branch> branches = split_into_branches(from_parents({-1, 0, 0, 0, 3}));
  ASSERT_EQ(branches.size(), 3u);
  for (const Branch& branch : branches) {
    EXPECT_EQ(branch.parent, -1);
    EXPECT_EQ(branch.nodes.front(), 0u);
  }
  EXPECT_EQ(branches[2].nodes, (Nodes{0, 3, 4}));
}

TEST(SplitIntoBranches, LoneNodesAndSeveralTrees) {
  Skeleton forest = from_parents({-1, -1, 1});
  forest.nodes[1].component = 1;
  forest.nodes[2].component = 1;
  const std::vector<Branch> branches = split_into_branches(forest);
  ASSERT_EQ(branches.size(), 2u);
  EXPECT_EQ(branches[0].nodes, (Nodes{0}));
  EXPECT_EQ(branches[1].nodes, (Nodes{1, 2}));
  EXPECT_EQ(branches[1].component, 1u);
  EXPECT_TRUE(split_into_branches(Skeleton{}).empty());
}

TEST(SplitIntoBranches, EveryEdgeInExactlyOneBranchOnRandomTrees) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<std::int32_t> parents{-1};
    const int size = 2 + trial * 3;
    for (int i = 1; i < size; ++i) {
      // Mostly chains, with a few branchings and a second tree now and then.
      const bool new_root = random() % 40 == 0;
      const bool branch = random() % 5 == 0;
      parents.push_back(new_root ? -1 : branch ? static_cast<std::int32_t>(random() % i) : i - 1);
    }
    const Skeleton skeleton = from_parents(parents);
    const std::vector<Branch> branches = split_into_branches(skeleton);
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    std::size_t edge_count = 0;
    for (std::size_t b = 0; b < branches.size(); ++b) {
      EXPECT_LT(branches[b].parent, static_cast<std::int32_t>(b));
      for (std::size_t i = 1; i < branches[b].nodes.size(); ++i) {
        const auto [u, v] = std::minmax(branches[b].nodes[i - 1], branches[b].nodes[i]);
        edges.insert({u, v});
        ++edge_count;
        EXPECT_TRUE(skeleton.nodes[v].parent == static_cast<std::int32_t>(u));
      }
    }
    EXPECT_EQ(edge_count, edges.size());
    EXPECT_EQ(edge_count, skeleton.size() - count_roots(skeleton));
  }
}

}  // namespace
}  // namespace geoskel
