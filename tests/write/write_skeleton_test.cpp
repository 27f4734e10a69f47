// Tests for write_skeleton: every format read back with read_skeleton gives the same nodes,
// positions bit for bit, radii and parents; unknown extensions and bad skeletons are refused.
#include <gtest/gtest.h>

#include "geoskel/write.hpp"
#include "write/write_test_util.hpp"

namespace geoskel {
namespace {

using test::catch_error;

void expect_same(const Skeleton& read, const Skeleton& written, bool has_radius, bool has_level,
                 const std::string& what) {
  ASSERT_EQ(read.size(), written.size()) << what;
  for (std::size_t i = 0; i < written.size(); ++i) {
    const SkeletonNode& a = read.nodes[i];
    const SkeletonNode& b = written.nodes[i];
    EXPECT_EQ(a.position, b.position) << what << " node " << i;
    EXPECT_EQ(a.parent, b.parent) << what << " node " << i;
    EXPECT_EQ(a.radius, has_radius ? b.radius : 0.0) << what << " node " << i;
    EXPECT_EQ(a.level, has_level ? b.level : -1) << what << " node " << i;
    EXPECT_EQ(a.component, b.component) << what << " node " << i;
  }
}

TEST(WriteSkeleton, EveryFormatRoundTrips) {
  const test::TempDir dir;
  for (const Skeleton& skeleton : {test::chain_skeleton(), test::forest_skeleton()}) {
    for (const std::string extension : {".swc", ".json", ".ply", ".obj", ".SWC"}) {
      const std::string path = dir.file("s" + extension);
      write_skeleton(skeleton, path);
      const bool radius = extension != ".obj";
      expect_same(read_skeleton(path), skeleton, radius, extension == ".json", extension);
    }
  }
}

TEST(WriteSkeleton, ResultOverloadRoundTrips) {
  const test::TempDir dir;
  const Result result = test::sample_result();
  for (const std::string extension : {".swc", ".json", ".ply", ".obj"}) {
    const std::string path = dir.file("r" + extension);
    write_skeleton(result, path);
    expect_same(read_skeleton(path), result.skeleton, extension != ".obj", extension == ".json",
                extension);
  }
}

TEST(WriteSkeleton, OutputIsDeterministic) {
  const test::TempDir dir;
  const Result result = test::sample_result();
  for (const std::string extension : {".swc", ".json", ".ply", ".obj"}) {
    write_skeleton(result, dir.file("a" + extension));
    write_skeleton(result, dir.file("b" + extension));
    EXPECT_EQ(test::read_bytes(dir.file("a" + extension)),
              test::read_bytes(dir.file("b" + extension)));
  }
}

TEST(WriteSkeleton, OverwritesAnExistingFile) {
  const test::TempDir dir;
  const std::string path = dir.file("s.swc");
  test::write_bytes(path, std::string(100000, 'x'));
  write_skeleton(test::chain_skeleton(), path);
  EXPECT_EQ(read_skeleton(path).size(), 3u);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"s.swc"});
}

TEST(WriteSkeleton, EmptySkeleton) {
  const test::TempDir dir;
  for (const std::string extension : {".swc", ".json", ".ply"}) {
    write_skeleton(Skeleton{}, dir.file("e" + extension));
    EXPECT_TRUE(read_skeleton(dir.file("e" + extension)).empty()) << extension;
  }
}

TEST(WriteSkeleton, UnknownExtension) {
  const test::TempDir dir;
  const auto error = catch_error([&] { write_skeleton(test::chain_skeleton(), dir.file("s.x")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadParams);
  EXPECT_EQ(error->message(),
            "unknown skeleton extension '.x' (expected .swc, .json, .ply, .obj, .vtk, .vtp, .csv)");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(WriteSkeleton, RefusesBrokenSkeletons) {
  const test::TempDir dir;
  Skeleton later_parent = test::chain_skeleton();
  later_parent.nodes[0].parent = 2;
  auto error = catch_error([&] { write_skeleton(later_parent, dir.file("s.swc")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadParams);

  Skeleton nan = test::chain_skeleton();
  nan.nodes[1].radius = std::nan("");
  error = catch_error([&] { write_skeleton(nan, dir.file("s.json")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace geoskel
