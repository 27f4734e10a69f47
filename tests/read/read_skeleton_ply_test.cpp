// Tests for the PLY skeleton reader: vertex and edge elements, optional radius, errors.
#include <gtest/gtest.h>

#include "read/skeleton_test_util.hpp"

namespace geoskel {
namespace {

TEST(ReadSkeletonPly, AsciiWithRadiusAndEdges) {
  const test::TempDir dir;
  const Skeleton skeleton = test::read_skeleton_text(
      dir, "s.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nproperty double radius\nelement edge 2\nproperty int vertex1\n"
      "property int vertex2\nend_header\n0 0 0 1\n1 0 0 0.5\n2 0 0 0.25\n2 1\n0 1\n");
  ASSERT_EQ(skeleton.size(), 3u);
  EXPECT_EQ(skeleton.nodes[1].parent, 0);
  EXPECT_EQ(skeleton.nodes[2].parent, 1);  // edges work in either direction
  EXPECT_EQ(skeleton.nodes[2].radius, 0.25);
}

TEST(ReadSkeletonPly, BinaryWithoutRadiusOrEdges) {
  const test::TempDir dir;
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  for (float v : {1.f, 2.f, 3.f, 4.f, 5.f, 6.f}) test::append_binary(bytes, v, true);
  const Skeleton skeleton = test::read_skeleton_text(dir, "s.ply", bytes);
  ASSERT_EQ(skeleton.size(), 2u);
  EXPECT_EQ(test::root_count(skeleton), 2u);
  EXPECT_EQ(skeleton.nodes[1].position, (Vec3{4, 5, 6}));
  EXPECT_EQ(skeleton.nodes[1].radius, 0.0);
}

TEST(ReadSkeletonPly, Errors) {
  const test::TempDir dir;
  const std::string vertices =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
      "property double z\n";
  auto error = test::read_skeleton_error(
      dir, "e.ply",
      vertices +
          "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
          "0 0 0\n1 1 1\n0 2\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_NE(error->message().find("edge 0"), std::string::npos) << error->what();

  error = test::read_skeleton_error(
      dir, "e.ply",
      vertices +
          "element edge 1\nproperty int vertex1\nproperty int v2\nend_header\n"
          "0 0 0\n1 1 1\n0 1\n");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("vertex2"), std::string::npos) << error->what();

  error = test::read_skeleton_error(dir, "e.ply", vertices + "end_header\n0 0 0\n");
  ASSERT_TRUE(error);
  EXPECT_NE(error->message().find("file ends after 1 of 2 vertices"), std::string::npos);
}

}  // namespace
}  // namespace geoskel
