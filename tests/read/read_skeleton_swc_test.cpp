// Tests for the SWC skeleton reader.
#include <gtest/gtest.h>

#include "read/skeleton_test_util.hpp"

namespace geoskel {
namespace {

TEST(ReadSkeletonSwc, ReadsColumnsAndComments) {
  const test::TempDir dir;
  const Skeleton skeleton = test::read_skeleton_text(
      dir, "t.swc",
      "# a comment\n\n1 1 0 0 0 2.5 -1\r\n2 3 1 0 0 1.5 1\n  3 3 1.5 1e-3 -2 0.5 2\n");
  ASSERT_EQ(skeleton.size(), 3u);
  EXPECT_EQ(skeleton.nodes[0].parent, -1);
  EXPECT_EQ(skeleton.nodes[1].parent, 0);
  EXPECT_EQ(skeleton.nodes[2].parent, 1);
  EXPECT_EQ(skeleton.nodes[2].position, (Vec3{1.5, 1e-3, -2}));
  EXPECT_EQ(skeleton.nodes[0].radius, 2.5);
  EXPECT_EQ(skeleton.nodes[2].level, -1);
}

TEST(ReadSkeletonSwc, ArbitraryIdsAndChildrenBeforeParents) {
  const test::TempDir dir;
  // Node 30's parent 10 comes after it; 7 is a second root.
  const Skeleton skeleton = test::read_skeleton_text(
      dir, "t.swc", "30 0 3 0 0 1 10\n10 0 1 0 0 1 -1\n7 0 9 9 9 1 -1\n40 0 4 0 0 1 30\n");
  ASSERT_EQ(skeleton.size(), 4u);
  test::expect_parents_first(skeleton);
  EXPECT_EQ(test::root_count(skeleton), 2u);
  // Parent-first order, earliest in the file first: 10, 30, 7, 40.
  EXPECT_EQ(skeleton.nodes[0].position.x, 1);
  EXPECT_EQ(skeleton.nodes[1].position.x, 3);
  EXPECT_EQ(skeleton.nodes[2].position.x, 9);
  EXPECT_EQ(skeleton.nodes[3].position.x, 4);
  EXPECT_EQ(skeleton.nodes[3].parent, 1);
  EXPECT_NE(skeleton.nodes[0].component, skeleton.nodes[2].component);
  EXPECT_EQ(skeleton.nodes[0].component, skeleton.nodes[3].component);
}

TEST(ReadSkeletonSwc, Errors) {
  const test::TempDir dir;
  struct Case {
    std::string text;
    ErrorKind kind;
    std::int64_t line;
  };
  const std::vector<Case> cases = {
      {"1 0 0 0 0 1 -1\n2 0 0 0\n", ErrorKind::kFormat, 2},
      {"1 0 0 zero 0 1 -1\n", ErrorKind::kFormat, 1},
      {"1 0 0 nan 0 1 -1\n", ErrorKind::kBadGeometry, 1},
      {"1 0 0 0 0 1 -1\n1 0 0 0 0 1 -1\n", ErrorKind::kFormat, 2},
      {"1 0 0 0 0 1 -1\n#\n2 0 0 0 0 1 5\n", ErrorKind::kFormat, 3},
      {"a 0 0 0 0 1 -1\n", ErrorKind::kFormat, 1},
  };
  for (const Case& c : cases) {
    const auto error = test::read_skeleton_error(dir, "e.swc", c.text);
    ASSERT_TRUE(error) << c.text;
    EXPECT_EQ(error->kind(), c.kind) << c.text;
    EXPECT_EQ(error->line(), c.line) << error->what();
  }
  const auto cycle = test::read_skeleton_error(dir, "c.swc", "1 0 0 0 0 1 2\n2 0 0 0 0 1 1\n");
  ASSERT_TRUE(cycle);
  EXPECT_NE(cycle->message().find("cycle"), std::string::npos);
}

}  // namespace
}  // namespace geoskel
