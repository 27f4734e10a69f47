#include <gtest/gtest.h>

#include "geoskel/view.hpp"

namespace geoskel {
namespace {

/// A chain of nodes along +z, 1 apart, with a side branch at z = 2 toward +x.
Skeleton chain_with_branch() {
  Skeleton s;
  for (int i = 0; i < 5; ++i) s.nodes.push_back({{0, 0, double(i)}, 1.0, i - 1, -1, 0});
  s.nodes.push_back({{1, 0, 2}, 0.5, 2, -1, 0});
  s.nodes.push_back({{2, 0, 2}, 0.5, 5, -1, 0});
  return s;
}

TEST(PointValues, FromSkeletonTakeTheNearestNodesLengthAndDepth) {
  const Skeleton skeleton = chain_with_branch();
  PointCloud cloud;
  cloud.points = {{0.2, 0.1, 0.1}, {0, 0.9, 3.9}, {2.1, 0, 2.2}, {1.0, 0.3, 1.9}};
  const PointValues v = point_values_from_skeleton(cloud, skeleton);
  ASSERT_EQ(v.distance.size(), 4u);
  EXPECT_EQ(v.node, (std::vector<std::int32_t>{0, 4, 6, 5}));
  EXPECT_DOUBLE_EQ(v.distance[0], 0.0);
  EXPECT_DOUBLE_EQ(v.distance[1], 4.0);
  EXPECT_DOUBLE_EQ(v.distance[2], 4.0);  // 2 up the chain, then 2 along the branch
  EXPECT_DOUBLE_EQ(v.distance[3], 3.0);
  EXPECT_EQ(v.level, (std::vector<std::int32_t>{0, 4, 4, 3}));  // edges from the root
  EXPECT_EQ(v.level_name, "edges from the root");
}

TEST(PointValues, FromSkeletonUseTheNodesLevelsWhereTheyHaveThem) {
  Skeleton skeleton = chain_with_branch();
  for (std::size_t i = 0; i < skeleton.size(); ++i)
    skeleton.nodes[i].level = static_cast<std::int32_t>(10 + i);
  PointCloud cloud;
  cloud.points = {{0, 0, 3.1}};
  const PointValues v = point_values_from_skeleton(cloud, skeleton);
  EXPECT_EQ(v.level[0], 13);
  EXPECT_EQ(v.level_name, "level (nearest node)");
}

TEST(PointValues, AnEmptySkeletonLeavesEveryValueUnknown) {
  PointCloud cloud;
  cloud.points = {{0, 0, 0}, {1, 1, 1}};
  const PointValues v = point_values_from_skeleton(cloud, Skeleton{});
  EXPECT_EQ(v.distance, (std::vector<double>{-1.0, -1.0}));
  EXPECT_EQ(v.level, (std::vector<std::int32_t>{-1, -1}));
}

TEST(PointValues, FromLabelsCopyTheRunsValues) {
  PointLabels labels;
  labels.distance = {0.5, 2.0};
  labels.level = {0, 3};
  labels.node = {1, 7};
  labels.component = {0, 0};
  const PointValues v = point_values_from_labels(labels);
  EXPECT_EQ(v.distance, labels.distance);
  EXPECT_EQ(v.level, labels.level);
  EXPECT_EQ(v.node, labels.node);
  EXPECT_EQ(v.distance_name, "geodesic distance");
}

}  // namespace
}  // namespace geoskel
