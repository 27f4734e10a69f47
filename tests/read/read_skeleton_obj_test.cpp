// Tests for the OBJ skeleton reader: polylines, index forms, merged duplicate vertices.
#include <gtest/gtest.h>

#include "read/skeleton_test_util.hpp"

namespace geoskel {
namespace {

TEST(ReadSkeletonObj, PolylinesBecomeParentLinks) {
  const test::TempDir dir;
  const Skeleton skeleton = test::read_skeleton_text(
      dir, "s.obj", "# c\no name\nv 0 0 0\nv 1 0 0\r\nv 2 0 0 1.0\nvn 0 0 1\nl 1 2 3\n");
  ASSERT_EQ(skeleton.size(), 3u);
  EXPECT_EQ(skeleton.nodes[0].parent, -1);
  EXPECT_EQ(skeleton.nodes[1].parent, 0);
  EXPECT_EQ(skeleton.nodes[2].parent, 1);
  EXPECT_EQ(skeleton.nodes[2].position, (Vec3{2, 0, 0}));
  EXPECT_EQ(skeleton.nodes[2].radius, 0.0);
}

TEST(ReadSkeletonObj, NegativeAndSlashIndices) {
  const test::TempDir dir;
  const Skeleton skeleton =
      test::read_skeleton_text(dir, "s.obj", "v 0 0 0\nv 1 0 0\nl -2 -1\nv 2 0 0\nl 2/1 3/2\n");
  ASSERT_EQ(skeleton.size(), 3u);
  EXPECT_EQ(skeleton.nodes[2].parent, 1);
}

// Branch polylines repeating a vertex of their parent branch merge into one tree.
TEST(ReadSkeletonObj, MergesVerticesAtTheSamePosition) {
  const test::TempDir dir;
  const Skeleton skeleton = test::read_skeleton_text(dir, "s.obj",
                                                     "v 0 0 0\nv 0 1 0\nv 0 2 0\n"
                                                     "v 0 1 0\nv 1 2 0\n"
                                                     "v -0 2 0\nv 0 3 0\n"
                                                     "l 1 2 3\nl 4 5\nl 6 7\n");
  ASSERT_EQ(skeleton.size(), 5u);
  EXPECT_EQ(test::root_count(skeleton), 1u);
  test::expect_parents_first(skeleton);
  EXPECT_EQ(skeleton.nodes[3].parent, 1);  // (1,2,0) hangs from (0,1,0)
  EXPECT_EQ(skeleton.nodes[4].parent, 2);  // (0,3,0) hangs from (0,2,0), -0 merged with 0
}

TEST(ReadSkeletonObj, DropsCyclesAndSelfLoops) {
  const test::TempDir dir;
  const Skeleton skeleton = test::read_skeleton_text(
      dir, "s.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 0\nl 1 2 3 4\nl 2 2\nv 5 5 5\n");
  ASSERT_EQ(skeleton.size(), 4u);
  test::expect_parents_first(skeleton);
  EXPECT_EQ(test::root_count(skeleton), 2u);  // the ring, and the lone vertex
}

TEST(ReadSkeletonObj, ChildWithLowerIndexThanParent) {
  const test::TempDir dir;
  const Skeleton skeleton =
      test::read_skeleton_text(dir, "s.obj", "v 0 0 0\nv 2 0 0\nv 1 0 0\nl 1 3 2\n");
  ASSERT_EQ(skeleton.size(), 3u);
  test::expect_parents_first(skeleton);
  EXPECT_EQ(skeleton.nodes[1].position.x, 1);
  EXPECT_EQ(skeleton.nodes[2].position.x, 2);
  EXPECT_EQ(skeleton.nodes[2].parent, 1);
}

TEST(ReadSkeletonObj, Errors) {
  const test::TempDir dir;
  struct Case {
    std::string text;
    ErrorKind kind;
    std::int64_t line;
  };
  const std::vector<Case> cases = {
      {"v 0 0\n", ErrorKind::kFormat, 1},
      {"v 0 a 0\n", ErrorKind::kFormat, 1},
      {"v 0 0 0\nv inf 0 0\n", ErrorKind::kBadGeometry, 2},
      {"v 0 0 0\nl 1 2\n", ErrorKind::kFormat, 2},
      {"v 0 0 0\nl 1 0\n", ErrorKind::kFormat, 2},
      {"v 0 0 0\nl -2 1\n", ErrorKind::kFormat, 2},
      {"v 0 0 0\nl 1 x\n", ErrorKind::kFormat, 2},
  };
  for (const Case& c : cases) {
    const auto error = test::read_skeleton_error(dir, "e.obj", c.text);
    ASSERT_TRUE(error) << c.text;
    EXPECT_EQ(error->kind(), c.kind) << c.text;
    EXPECT_EQ(error->line(), c.line) << error->what();
  }
}

}  // namespace
}  // namespace geoskel
