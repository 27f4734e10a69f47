#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "geoskel/error.hpp"
#include "geoskel/view.hpp"
#include "geoskel/write.hpp"

namespace geoskel {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("geoskel_labelled_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(ReadLabelledCloud, ReadsBackTheLabelsPlyOfARun) {
  PointCloud cloud;
  cloud.points = {{1, 2, 3}, {4, 5, 6}, {-1, 0.5, 2}};
  PointLabels labels;
  labels.distance = {0.0, 1.5, -1.0};
  labels.level = {-1, 2, -1};
  labels.node = {0, 3, -1};
  labels.component = {0, 0, 0};
  const std::string path = temp_path("run.ply");
  write_labels_ply(cloud, labels, path);
  const LabelledCloud read = read_labelled_cloud(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(read.has_labels);
  EXPECT_EQ(read.cloud.points, cloud.points);
  EXPECT_EQ(read.values.distance, labels.distance);
  EXPECT_EQ(read.values.level, labels.level);
  EXPECT_EQ(read.values.node, labels.node);
}

TEST(ReadLabelledCloud, APlainCloudHasNoLabels) {
  const std::string path = temp_path("plain.xyz");
  std::ofstream(path) << "0 0 0\n1 2 3\n";
  const LabelledCloud read = read_labelled_cloud(path);
  std::filesystem::remove(path);
  EXPECT_FALSE(read.has_labels);
  EXPECT_EQ(read.cloud.size(), 2u);
}

TEST(ReadLabelledCloud, APlyWithoutLabelColumnsIsAPlainCloud) {
  const std::string path = temp_path("plain.ply");
  std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                         "property float y\nproperty float z\nproperty float distance\n"
                         "end_header\n0 0 0 1\n1 1 1 2\n";
  const LabelledCloud read = read_labelled_cloud(path);
  std::filesystem::remove(path);
  EXPECT_FALSE(read.has_labels);
  EXPECT_EQ(read.cloud.size(), 2u);
}

// A labels PLY with float level and node columns, so that NaN, fractions and huge values can
// be written; distance stays 0.
std::string labels_ply_with(const std::string& level, const std::string& node) {
  return "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
         "property float z\nproperty float distance\nproperty float level\n"
         "property double node\nend_header\n0 0 0 0 1 2\n1 1 1 0 " +
         level + " " + node + "\n";
}

TEST(ReadLabelledCloud, NanOrNegativeLabelsMeanNone) {
  const std::string path = temp_path("nan_labels.ply");
  for (const auto& [level, node] :
       {std::pair<std::string, std::string>{"nan", "nan"}, {"-5", "-1e300"}, {"-inf", "-0.5"}}) {
    SCOPED_TRACE(level + " " + node);
    std::ofstream(path) << labels_ply_with(level, node);
    const LabelledCloud read = read_labelled_cloud(path);
    ASSERT_TRUE(read.has_labels);
    EXPECT_EQ(read.values.level, (std::vector<std::int32_t>{1, -1}));
    EXPECT_EQ(read.values.node, (std::vector<std::int32_t>{2, -1}));
  }
  std::filesystem::remove(path);
}

TEST(ReadLabelledCloud, HugeOrFractionalLabelsAreRefusedNamingTheFile) {
  const std::string path = temp_path("bad_labels.ply");
  struct Case {
    std::string level, node, message;
  };
  for (const Case& bad : {Case{"3e9", "0", "vertex 1 has level 3e+09, not a label"},
                          Case{"inf", "0", "vertex 1 has level inf, not a label"},
                          Case{"2", "1e300", "vertex 1 has node 1e+300, not a label"},
                          Case{"2.5", "0", "vertex 1 has level 2.5, not a label"}}) {
    SCOPED_TRACE(bad.level + " " + bad.node);
    std::ofstream(path) << labels_ply_with(bad.level, bad.node);
    try {
      read_labelled_cloud(path);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kFormat);
      EXPECT_EQ(e.path(), path);
      EXPECT_EQ(e.message().rfind(bad.message, 0), 0u) << e.what();
    }
  }
  // The largest int32 is still a label.
  std::ofstream(path) << labels_ply_with("2147483647", "0");
  EXPECT_EQ(read_labelled_cloud(path).values.level.back(), 2147483647);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace geoskel
