#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace geoskel
