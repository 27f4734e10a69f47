#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel {
namespace {

/// A skeleton from parent links alone (positions along x, radius 1).
Skeleton from_parents(const std::vector<std::int32_t>& parents) {
  Skeleton s;
  for (std::size_t i = 0; i < parents.size(); ++i) {
    SkeletonNode node;
    node.position = {static_cast<double>(i), 0.0, 0.0};
    node.radius = 1.0;
    node.parent = parents[i];
    s.nodes.push_back(node);
  }
  return s;
}

TEST(SkeletonTopology, Path) {
  const Skeleton s = from_parents({-1, 0, 1, 2});
  EXPECT_EQ(child_counts(s), (std::vector<std::uint32_t>{1, 1, 1, 0}));
  EXPECT_EQ(count_branch_nodes(s), 0u);
  EXPECT_EQ(count_endpoints(s), 2u);  // the tip and the root with one child
  EXPECT_EQ(count_roots(s), 1u);
}

TEST(SkeletonTopology, Y) {
  // 0 - 1 - 2 < (3 - 5), (4 - 6)
  const Skeleton s = from_parents({-1, 0, 1, 2, 2, 3, 4});
  EXPECT_EQ(child_counts(s), (std::vector<std::uint32_t>{1, 1, 2, 1, 1, 0, 0}));
  EXPECT_EQ(count_branch_nodes(s), 1u);
  EXPECT_EQ(count_endpoints(s), 3u);
  EXPECT_EQ(count_roots(s), 1u);
}

TEST(SkeletonTopology, StarRootedAtItsCentre) {
  // Four limbs of two nodes each from root 0: the root has degree 4.
  const Skeleton s = from_parents({-1, 0, 1, 0, 3, 0, 5, 0, 7});
  EXPECT_EQ(child_counts(s), (std::vector<std::uint32_t>{4, 1, 0, 1, 0, 1, 0, 1, 0}));
  EXPECT_EQ(count_branch_nodes(s), 1u);
  EXPECT_EQ(count_endpoints(s), 4u);
  EXPECT_EQ(count_roots(s), 1u);
  // Three limbs: still a branch node at the root.
  EXPECT_EQ(count_branch_nodes(from_parents({-1, 0, 0, 0})), 1u);
  EXPECT_EQ(count_endpoints(from_parents({-1, 0, 0, 0})), 3u);
}

TEST(SkeletonTopology, RootWithTwoChildrenIsTheMiddleOfACurve) {
  // A curve rooted in its middle: 2 - 1 - 0 - 3 - 4. The root has two children but degree 2,
  // so it is no branch node (as count_endpoints treats the root of a path as an end). Note:
  // skeleton.hpp documents count_branch_nodes as "nodes with two or more children", which
  // would count this root; the implementation (and support/centerline.hpp's truth count) use
  // degree >= 3. This test pins the degree semantics.
  const Skeleton s = from_parents({-1, 0, 1, 0, 3});
  EXPECT_EQ(child_counts(s), (std::vector<std::uint32_t>{2, 1, 0, 1, 0}));
  EXPECT_EQ(count_branch_nodes(s), 0u);
  EXPECT_EQ(count_endpoints(s), 2u);
  EXPECT_EQ(count_roots(s), 1u);
}

TEST(SkeletonTopology, LoneNode) {
  const Skeleton s = from_parents({-1});
  EXPECT_EQ(child_counts(s), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(count_branch_nodes(s), 0u);
  EXPECT_EQ(count_endpoints(s), 1u);
  EXPECT_EQ(count_roots(s), 1u);
}

TEST(SkeletonTopology, Forest) {
  // A path (0-1-2), a lone node (3), a Y (4-5 < 6, 7) and a two-node curve (8-9).
  const Skeleton s = from_parents({-1, 0, 1, -1, -1, 4, 5, 5, -1, 8});
  EXPECT_EQ(child_counts(s), (std::vector<std::uint32_t>{1, 1, 0, 0, 1, 2, 0, 0, 1, 0}));
  EXPECT_EQ(count_branch_nodes(s), 1u);
  EXPECT_EQ(count_endpoints(s), 2u + 1u + 3u + 2u);
  EXPECT_EQ(count_roots(s), 4u);
}

TEST(SkeletonTopology, Empty) {
  const Skeleton s;
  EXPECT_TRUE(child_counts(s).empty());
  EXPECT_EQ(count_branch_nodes(s), 0u);
  EXPECT_EQ(count_endpoints(s), 0u);
  EXPECT_EQ(count_roots(s), 0u);
}

}  // namespace
}  // namespace geoskel
