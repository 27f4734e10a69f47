// Loop edges (Params::keep_loops) in every skeleton format: present where the format can hold
// them, a comment in SWC, and every file still read back as a tree.
#include <gtest/gtest.h>

#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "geoskel/write.hpp"
#include "write/write_test_util.hpp"

namespace geoskel {
namespace {

// A ring cut open: 0 -> 1 -> 2 and 0 -> 3, with the loop edge 2-3 closing it.
Skeleton ring_skeleton() {
  Skeleton skeleton;
  const std::vector<std::pair<Vec3, std::int32_t>> nodes = {
      {{0, 0, 0}, -1}, {{1, 0, 0}, 0}, {{1, 1, 0}, 1}, {{0, 1, 0}, 0}};
  for (const auto& [position, parent] : nodes) {
    SkeletonNode node;
    node.position = position;
    node.parent = parent;
    node.radius = 0.25;
    skeleton.nodes.push_back(node);
  }
  skeleton.loop_edges = {{2, 3}};
  return skeleton;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(WriteLoopEdges, EveryFormatCarriesTheLoop) {
  const Skeleton ring = ring_skeleton();
  const std::string json = format_skeleton(ring, "json");
  EXPECT_TRUE(contains(json,
                       "\"edges\":[\n[1,2],\n[2,3],\n[1,4]],\n\"loops\":[\n[3,4]],\n"
                       "\"loop_count\":1,\n\"params\":"))
      << json;
  EXPECT_TRUE(contains(format_skeleton(ring, "swc"), "\n4 0 0 1 0 0.25 1\n# loop 3 4\n"));
  const std::string ply = format_skeleton(ring, "ply");
  EXPECT_TRUE(contains(ply, "element edge 4\n"));
  EXPECT_TRUE(contains(ply, "0 1\n1 2\n0 3\n2 3\n"));
  EXPECT_TRUE(contains(format_skeleton(ring, "obj"), "l 1 2\nl 2 3\nl 1 4\nl 3 4\n"));
  // The root with two children is the middle of one branch, 2-1-0-3; the loop is a second line.
  const std::string vtk = format_skeleton(ring, "vtk");
  EXPECT_TRUE(contains(vtk, "LINES 2 8\n4 2 1 0 3\n2 2 3\n")) << vtk;
  EXPECT_TRUE(contains(vtk, "CELL_DATA 2\nSCALARS branch_id int 1\nLOOKUP_TABLE default\n0\n-1\n"));
  EXPECT_TRUE(contains(vtk, "parent_branch 1 2 int\n-1\n-1\nbranch_order 1 2 int\n0\n-1\n"));
  const std::string vtp = format_skeleton(ring, "vtp");
  EXPECT_TRUE(contains(vtp, "NumberOfLines=\"2\"")) << vtp;
  EXPECT_TRUE(contains(vtp, "Name=\"connectivity\" format=\"ascii\">\n2\n1\n0\n3\n2\n3\n<"));
  EXPECT_TRUE(contains(vtp, "Name=\"offsets\" format=\"ascii\">\n4\n6\n<"));
  EXPECT_TRUE(contains(vtp, "Name=\"branch_id\" format=\"ascii\">\n0\n-1\n<"));
  EXPECT_TRUE(contains(vtp, "Name=\"branch_order\" format=\"ascii\">\n0\n-1\n<"));
}

TEST(WriteLoopEdges, FilesWithLoopsReadBackAsTrees) {
  const test::TempDir dir;
  for (const char* name : {"s.swc", "s.json", "s.ply", "s.obj"}) {
    SCOPED_TRACE(name);
    write_skeleton(ring_skeleton(), dir.file(name));
    const Skeleton back = read_skeleton(dir.file(name));
    ASSERT_EQ(back.size(), 4u);
    EXPECT_EQ(count_roots(back), 1u);
    EXPECT_TRUE(back.loop_edges.empty());
  }
}

TEST(WriteLoopEdges, RefusesALoopEdgeOutsideTheNodes) {
  Skeleton ring = ring_skeleton();
  ring.loop_edges = {{2, 4}};
  EXPECT_THROW(format_skeleton(ring, "json"), Error);
  ring.loop_edges = {{3, 3}};
  EXPECT_THROW(format_skeleton(ring, "ply"), Error);
}

}  // namespace
}  // namespace geoskel
