// Tests for the cylinder table (.csv) and the per-branch polylines (JSON): one row per edge in
// branch order with the documented radius rule, and each branch's length, mean radius and nodes.
#include <gtest/gtest.h>

#include "geoskel/version.hpp"
#include "geoskel/write.hpp"
#include "write/write_test_util.hpp"

namespace geoskel {
namespace {

// A stem 0-1-2 (radii 1, 0.8, 0.6) that forks at node 2 into 2-3 (0.25) and 2-4-5 (0.5, 0.25).
Skeleton tree_skeleton() {
  Skeleton skeleton;
  const std::vector<std::tuple<Vec3, std::int32_t, double>> nodes = {
      {{0, 0, 0}, -1, 1},   {{0, 0, 2}, 0, 0.75}, {{0, 0, 3}, 1, 0.5},
      {{0, 3, 7}, 2, 0.25}, {{1, 0, 3}, 2, 0.5},  {{1, 0, 5}, 4, 0.25}};
  for (const auto& [position, parent, radius] : nodes) {
    SkeletonNode node;
    node.position = position;
    node.parent = parent;
    node.radius = radius;
    skeleton.nodes.push_back(node);
  }
  return skeleton;
}

TEST(WriteCylinderCsv, OneRowPerEdgeByBranch) {
  const test::TempDir dir;
  write_skeleton(tree_skeleton(), dir.file("t.csv"));
  EXPECT_EQ(test::read_bytes(dir.file("t.csv")),
            "start_x,start_y,start_z,end_x,end_y,end_z,radius,length,branch_id,parent_branch,"
            "branch_order\n"
            // The stem: means of the two ends.
            "0,0,0,0,0,2,0.875,2,0,-1,0\n"
            "0,0,2,0,0,3,0.625,1,0,-1,0\n"
            // Out of the branch node: the end node's radius; then means again.
            "0,0,3,0,3,7,0.25,5,1,0,1\n"
            "0,0,3,1,0,3,0.5,1,2,0,1\n"
            "1,0,3,1,0,5,0.375,2,2,0,1\n");
}

TEST(WriteBranchesJson, PolylinesWithLengthAndMeanRadius) {
  const test::TempDir dir;
  write_branches_json(tree_skeleton(), dir.file("b.json"));
  EXPECT_EQ(test::read_bytes(dir.file("b.json")),
            std::string("{\"generator\":\"geoskel ") + kVersion +
                "\",\"branches\":[\n"
                "{\"id\":0,\"parent\":-1,\"order\":0,\"component\":0,\"length\":3,"
                // (2 * 0.875 + 1 * 0.625) / 3
                "\"mean_radius\":0.7916666666666666,\"nodes\":[1,2,3],"
                "\"points\":[[0,0,0],[0,0,2],[0,0,3]]},\n"
                "{\"id\":1,\"parent\":0,\"order\":1,\"component\":0,\"length\":5,"
                "\"mean_radius\":0.25,\"nodes\":[3,4],\"points\":[[0,0,3],[0,3,7]]},\n"
                "{\"id\":2,\"parent\":0,\"order\":1,\"component\":0,\"length\":3,"
                // (1 * 0.5 + 2 * 0.375) / 3
                "\"mean_radius\":0.4166666666666667,\"nodes\":[3,5,6],"
                "\"points\":[[0,0,3],[1,0,3],[1,0,5]]}\n]}\n");
}

TEST(WriteBranchesJson, LoneNodeAndEmptySkeleton) {
  Skeleton lone;
  lone.nodes.resize(1);
  lone.nodes[0].radius = 0.5;
  EXPECT_NE(format_branches_json(lone).find("\"length\":0,\"mean_radius\":0.5,\"nodes\":[1]"),
            std::string::npos);
  EXPECT_EQ(format_branches_json(Skeleton{}),
            std::string("{\"generator\":\"geoskel ") + kVersion + "\",\"branches\":[\n]}\n");
}

TEST(WriteBranchesJson, RefusesBrokenSkeletonAndLeavesNoFile) {
  const test::TempDir dir;
  Skeleton broken = tree_skeleton();
  broken.nodes[3].radius = std::nan("");
  const auto error = test::catch_error([&] { write_branches_json(broken, dir.file("b.json")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace geoskel
