// Tests for the JSON skeleton reader and its small JSON parser.
#include <gtest/gtest.h>

#include "read/skeleton_test_util.hpp"

namespace geoskel {
namespace {

TEST(ReadSkeletonJson, ReadsNodesEdgesAndIgnoresOtherKeys) {
  const test::TempDir dir;
  const Skeleton skeleton = test::read_skeleton_text(dir, "s.json", R"({
    "version": "x", "nodes": [
      {"id": 1, "x": 0.5, "y": -1e-3, "z": 2E2, "radius": 0.25, "level": 0},
      {"id": 2, "x": 1, "y": 0, "z": 0, "radius": 0.125, "level": 1, "extra": [1, {"a": null}]},
      {"id": 3, "x": 2, "y": 0, "z": 0}
    ],
    "edges": [[1, 2], [2, 3]],
    "params": {"source": "lowest-z", "nested": {"s": "q\"\\\u00e9\ud83d\ude00"}, "t": true, "f": false}
  })");
  ASSERT_EQ(skeleton.size(), 3u);
  EXPECT_EQ(skeleton.nodes[0].position, (Vec3{0.5, -1e-3, 200}));
  EXPECT_EQ(skeleton.nodes[0].radius, 0.25);
  EXPECT_EQ(skeleton.nodes[1].level, 1);
  EXPECT_EQ(skeleton.nodes[2].level, -1);
  EXPECT_EQ(skeleton.nodes[2].radius, 0.0);
  EXPECT_EQ(skeleton.nodes[1].parent, 0);
  EXPECT_EQ(skeleton.nodes[2].parent, 1);
}

TEST(ReadSkeletonJson, ReordersParentsFirst) {
  const test::TempDir dir;
  const Skeleton skeleton = test::read_skeleton_text(
      dir, "s.json",
      R"({"nodes":[{"id":5,"x":5,"y":0,"z":0},{"id":9,"x":9,"y":0,"z":0}],"edges":[[9,5]]})");
  ASSERT_EQ(skeleton.size(), 2u);
  EXPECT_EQ(skeleton.nodes[0].position.x, 9);
  EXPECT_EQ(skeleton.nodes[1].parent, 0);
}

TEST(ReadSkeletonJson, Errors) {
  const test::TempDir dir;
  const std::vector<std::string> bad = {
      R"([1, 2])",
      R"({"nodes": 3})",
      R"({"nodes":[{"id":1,"x":0,"y":0}]})",
      R"({"nodes":[{"id":1,"x":"0","y":0,"z":0}]})",
      R"({"nodes":[{"id":1.5,"x":0,"y":0,"z":0}]})",
      R"({"nodes":[{"id":1,"x":0,"y":0,"z":0},{"id":1,"x":0,"y":0,"z":0}]})",
      R"({"nodes":[{"id":1,"x":0,"y":0,"z":0}],"edges":[[1,2]]})",
      R"({"nodes":[{"id":1,"x":0,"y":0,"z":0}],"edges":[[1]]})",
      R"({"nodes":[{"id":1,"x":0,"y":0,"z":0},{"id":2,"x":0,"y":0,"z":0}],"edges":[[1,2],[2,1]]})",
      R"({"nodes":[{"id":1,"x":0,"y":0,"z":0}],})",
      R"({"nodes":[{"id":1,"x":0,"y":0,"z":0}]} trailing)",
      R"({"nodes":[{"id":1,"x":-nan,"y":0,"z":0}]})",
      R"({"nodes":[{"id":1,"x":0,"y":0,"z":0}])",
      R"({"nodes":"unterminated)",
      std::string(5000, '[') + std::string(5000, ']'),
  };
  for (const std::string& text : bad) {
    const auto error = test::read_skeleton_error(dir, "e.json", text);
    ASSERT_TRUE(error) << text;
    EXPECT_EQ(error->kind(), ErrorKind::kFormat) << text.substr(0, 80);
  }
  const auto error = test::read_skeleton_error(dir, "l.json", "{\"nodes\":[\n\n  {\"id\":1}]}");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->line(), 3);
}

}  // namespace
}  // namespace geoskel
