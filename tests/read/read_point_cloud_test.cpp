// Tests for read_point_cloud: the choice of reader by extension and the file-level errors.
#include <gtest/gtest.h>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::catch_error;

TEST(ReadPointCloud, DispatchesByExtensionCaseInsensitively) {
  const test::TempDir dir;
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n1 2 3\n";
  for (const std::string name : {"a.ply", "b.PLY", "c.Ply"}) {
    test::write_bytes(dir.file(name), ply);
    const PointCloud cloud = read_point_cloud(dir.file(name));
    ASSERT_EQ(cloud.size(), 1u) << name;
    EXPECT_EQ(cloud.points[0], (Vec3{1, 2, 3}));
  }
  for (const std::string name : {"a.xyz", "b.txt", "c.csv", "d.pts", "e.XYZ", "f.CSV"}) {
    test::write_bytes(dir.file(name), "4,5,6\n7 8 9\n");
    const PointCloud cloud = read_point_cloud(dir.file(name));
    ASSERT_EQ(cloud.size(), 2u) << name;
    EXPECT_EQ(cloud.points[1], (Vec3{7, 8, 9}));
  }
}

TEST(ReadPointCloud, UnknownExtension) {
  const auto error = catch_error([] { read_point_cloud("/somewhere/cloud.foo"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->path(), "/somewhere/cloud.foo");
  EXPECT_EQ(error->message(),
            "unknown point cloud extension '.foo' (expected .ply, .xyz, .txt, .csv, .pts, .pcd, "
            ".las, .laz, .obj, .off, .stl)");
}

TEST(ReadPointCloud, MissingFile) {
  const test::TempDir dir;
  const std::string path = dir.file("absent.ply");
  const auto error = catch_error([&] { read_point_cloud(path); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kIo);
  EXPECT_EQ(error->path(), path);
  EXPECT_EQ(error->message(), "cannot open: No such file or directory");
}

TEST(ReadPointCloud, Directory) {
  const test::TempDir dir;
  std::filesystem::create_directory(dir.path() / "folder.xyz");
  const auto error = catch_error([&] { read_point_cloud(dir.file("folder.xyz")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kIo);
  EXPECT_EQ(error->message(), "is a directory");
}

TEST(ReadPointCloud, EmptyFile) {
  const test::TempDir dir;
  for (const std::string name : {"empty.ply", "empty.xyz"}) {
    test::write_bytes(dir.file(name), "");
    const auto error = catch_error([&] { read_point_cloud(dir.file(name)); });
    ASSERT_TRUE(error);
    EXPECT_EQ(error->kind(), ErrorKind::kFormat);
    EXPECT_EQ(error->message(), "empty file");
  }
}

TEST(ReadPointCloud, NoPoints) {
  const test::TempDir dir;
  test::write_bytes(dir.file("comments.xyz"), "# only a comment\n");
  test::write_bytes(dir.file("zero.ply"),
                    "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                    "property float y\nproperty float z\nend_header\n");
  for (const std::string name : {"comments.xyz", "zero.ply"}) {
    const auto error = catch_error([&] { read_point_cloud(dir.file(name)); });
    ASSERT_TRUE(error);
    EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
    EXPECT_EQ(error->message(), "no points");
  }
}

TEST(ReadPointCloud, ErrorsNameTheFile) {
  const test::TempDir dir;
  const std::string path = dir.file("bad.xyz");
  test::write_bytes(path, "1 2 3\n1 2\n");
  const auto error = catch_error([&] { read_point_cloud(path); });
  ASSERT_TRUE(error);
  EXPECT_EQ(std::string(error->what()), path + ": line 2: expected at least 3 numbers (x y z)");
}

TEST(ReadPointCloud, ReadsSharedTreeFiles) {
  const std::string path = test::shared_data("trees/tree_small_0_res_100.ply");
  if (path.empty()) GTEST_SKIP() << "shared data not found (GEOSKEL_SHARED_DATA_DIR)";
  EXPECT_EQ(read_point_cloud(path).size(), 2196u);
  const std::string xyz = test::shared_data("trees/tree1.xyz");
  if (!xyz.empty()) {
    EXPECT_EQ(read_point_cloud(xyz).size(), 11855u);
  }
}

}  // namespace
}  // namespace geoskel
