// Tests for write_labels_ply: the header, the record layout, and size checks.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "geoskel/read.hpp"
#include "geoskel/write.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::catch_error;

struct Labelled {
  PointCloud cloud;
  PointLabels labels;
};

Labelled sample() {
  Labelled s;
  s.cloud.points = {{0.1, 0.2, 0.3}, {1.0 / 3.0, -5, 1e300}, {7, 8, 9}};
  s.labels.distance = {0.0, 2.5, -1.0};
  s.labels.level = {-1, 3, 4};
  s.labels.node = {0, 5, 2147483647};
  s.labels.component = {0, 0, 1};
  return s;
}

TEST(WriteLabelsPly, ReadsBackAsTheSamePoints) {
  const test::TempDir dir;
  const Labelled s = sample();
  write_labels_ply(s.cloud, s.labels, dir.file("labels.ply"));
  const PointCloud cloud = read_point_cloud(dir.file("labels.ply"));
  ASSERT_EQ(cloud.size(), s.cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) EXPECT_EQ(cloud.points[i], s.cloud.points[i]);
}

TEST(WriteLabelsPly, HeaderAndRecordLayout) {
  const test::TempDir dir;
  const Labelled s = sample();
  write_labels_ply(s.cloud, s.labels, dir.file("labels.ply"));
  const std::string bytes = test::read_bytes(dir.file("labels.ply"));
  const std::string end = "end_header\n";
  const std::size_t data = bytes.find(end) + end.size();
  const std::string header = bytes.substr(0, data);
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(header.find("element vertex 3\nproperty double x\nproperty double y\n"
                        "property double z\nproperty double distance\nproperty int level\n"
                        "property int node\nproperty int component\n"
                        "property float fit_distance\nend_header\n"),
            std::string::npos);
  ASSERT_EQ(bytes.size() - data, 3 * 48u);
  std::string expected;
  for (std::size_t i = 0; i < 3; ++i) {
    test::append_binary(expected, s.cloud.points[i].x);
    test::append_binary(expected, s.cloud.points[i].y);
    test::append_binary(expected, s.cloud.points[i].z);
    test::append_binary(expected, s.labels.distance[i]);
    test::append_binary(expected, s.labels.level[i]);
    test::append_binary(expected, s.labels.node[i]);
    test::append_binary(expected, static_cast<std::int32_t>(s.labels.component[i]));
    test::append_binary(expected, std::numeric_limits<float>::quiet_NaN());  // no fit computed
  }
  EXPECT_EQ(bytes.substr(data), expected);
}

TEST(WriteLabelsPly, FitDistanceIsTheLastFloat) {
  const test::TempDir dir;
  Labelled s = sample();
  s.labels.fit_distance = {0.25, -1.0, 1e9};
  write_labels_ply(s.cloud, s.labels, dir.file("labels.ply"));
  const std::string bytes = test::read_bytes(dir.file("labels.ply"));
  for (std::size_t i = 0; i < 3; ++i) {
    std::string expected;
    test::append_binary(expected, static_cast<float>(s.labels.fit_distance[i]));
    EXPECT_EQ(bytes.substr(bytes.size() - (3 - i) * 48 + 44, 4), expected) << i;
  }
  s.labels.fit_distance.pop_back();
  EXPECT_TRUE(catch_error([&] { write_labels_ply(s.cloud, s.labels, dir.file("bad.ply")); }));
}

TEST(WriteLabelsPly, RefusesMismatchedSizes) {
  const test::TempDir dir;
  Labelled s = sample();
  s.labels.node.pop_back();
  const auto error =
      catch_error([&] { write_labels_ply(s.cloud, s.labels, dir.file("labels.ply")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadParams);
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace geoskel
