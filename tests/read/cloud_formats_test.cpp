// Tests for the format table and the stream / memory entry points: names and extensions map to
// the same formats, a stream needs its format, and the format option overrides the extension.
#include <gtest/gtest.h>

#include <sstream>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::catch_error;

TEST(CloudFormats, NamesAndExtensions) {
  EXPECT_EQ(parse_cloud_format("PLY"), CloudFormat::kPly);
  EXPECT_EQ(parse_cloud_format("csv"), CloudFormat::kText);
  EXPECT_EQ(parse_cloud_format("laz"), CloudFormat::kLas);
  EXPECT_EQ(cloud_format_of_path("/a/b.Pcd"), CloudFormat::kPcd);
  EXPECT_EQ(cloud_format_of_path("mesh.stl"), CloudFormat::kStl);
  EXPECT_EQ(cloud_format_of_path("noext"), CloudFormat::kAuto);
  EXPECT_EQ(cloud_format_of_path("x.foo"), CloudFormat::kAuto);
  EXPECT_EQ(cloud_format_names(), "ply, xyz, txt, csv, pts, pcd, las, laz, obj, off, stl");
  const auto error = catch_error([] { parse_cloud_format("e57"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadParams);
  EXPECT_EQ(error->message(),
            "unknown point cloud format 'e57' (expected " + cloud_format_names() + ")");
}

TEST(CloudFormats, StreamNeedsAFormat) {
  std::istringstream in("1 2 3\n");
  const auto error = catch_error([&] { read_point_cloud(in, ReadOptions{}); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadParams);
  EXPECT_EQ(error->path(), "-");
}

TEST(CloudFormats, StreamWithFormat) {
  std::istringstream in("OFF\n2 0 0\n1 2 3\n4 5 6\n");
  ReadOptions options;
  options.format = CloudFormat::kOff;
  ReadInfo info;
  const PointCloud cloud = read_point_cloud(in, options, "-", &info);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.points[1], (Vec3{4, 5, 6}));
  EXPECT_EQ(info.format, CloudFormat::kOff);
  std::istringstream empty("");
  const auto error = catch_error([&] { read_point_cloud(empty, options); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(), "empty file");
}

TEST(CloudFormats, FormatOptionOverridesTheExtension) {
  const test::TempDir dir;
  test::write_bytes(dir.file("points.dat"), "1 2 3\n");
  ReadOptions options;
  options.format = CloudFormat::kText;
  EXPECT_EQ(read_point_cloud(dir.file("points.dat"), options).size(), 1u);
  EXPECT_FALSE(catch_error([&] { read_point_cloud(dir.file("points.dat")); })->message().empty());
}

}  // namespace
}  // namespace geoskel
