// Tests for the PLY skeleton writer: the header, and that point readers accept the file too.
#include <gtest/gtest.h>

#include "geoskel/read.hpp"
#include "geoskel/version.hpp"
#include "geoskel/write.hpp"
#include "write/write_test_util.hpp"

namespace geoskel {
namespace {

TEST(WritePly, ExactTextOfAChain) {
  const test::TempDir dir;
  write_skeleton(test::chain_skeleton(), dir.file("s.ply"));
  EXPECT_EQ(test::read_bytes(dir.file("s.ply")),
            std::string("ply\nformat ascii 1.0\ncomment geoskel ") + kVersion +
                " skeletal curves (Verroust & Lazarus 1999)\n"
                "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                "property double radius\nelement edge 2\nproperty int vertex1\n"
                "property int vertex2\nend_header\n"
                "0 0 0 1\n1 0.5 -2 0.25\n1.5 1e-07 3 0.1\n0 1\n1 2\n");
}

TEST(WritePly, NodesReadBackAsAPointCloud) {
  const test::TempDir dir;
  const Skeleton skeleton = test::forest_skeleton();
  write_skeleton(skeleton, dir.file("s.ply"));
  const PointCloud cloud = read_point_cloud(dir.file("s.ply"));
  ASSERT_EQ(cloud.size(), skeleton.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    EXPECT_EQ(cloud.points[i], skeleton.nodes[i].position);
}

}  // namespace
}  // namespace geoskel
