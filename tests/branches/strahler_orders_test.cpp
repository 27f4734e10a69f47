#include <gtest/gtest.h>

#include "geoskel/branches.hpp"

namespace geoskel {
namespace {

/// Branches with the given parents (nodes are not used by strahler_orders).
std::vector<Branch> tree(const std::vector<std::int32_t>& parents) {
  std::vector<Branch> branches(parents.size());
  for (std::size_t i = 0; i < parents.size(); ++i) branches[i].parent = parents[i];
  return branches;
}

TEST(StrahlerOrders, HandMadeTree) {
  // 0 -> {1, 2}; 1 -> {3, 4}; 2 -> {5}; 4 -> {6, 7}
  //   3, 5, 6, 7 are tips (1); 4 = 2 (two 1s); 2 = 1 (one child of 1); 1 = 2 (children 1 and
  //   2: the largest is unique); 0 = 2 (children 2 and 1).
  const std::vector<std::uint32_t> orders = strahler_orders(tree({-1, 0, 0, 1, 1, 2, 4, 4}));
  EXPECT_EQ(orders, (std::vector<std::uint32_t>{2, 2, 1, 1, 2, 1, 1, 1}));
}

TEST(StrahlerOrders, FullBinaryTreeOfDepthThree) {
  const std::vector<std::uint32_t> orders = strahler_orders(tree({-1, 0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(orders, (std::vector<std::uint32_t>{3, 2, 2, 1, 1, 1, 1}));
}

TEST(StrahlerOrders, ForestAndEmpty) {
  EXPECT_EQ(strahler_orders(tree({-1, -1, 1, 1})), (std::vector<std::uint32_t>{1, 2, 1, 1}));
  EXPECT_TRUE(strahler_orders({}).empty());
}

}  // namespace
}  // namespace geoskel
