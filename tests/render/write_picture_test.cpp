#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "geoskel/error.hpp"
#include "geoskel/render.hpp"
#include "render/render_test_shapes.hpp"

namespace geoskel {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("geoskel_pictures_" + std::to_string(::getpid()) + "_" + name);
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(WritePicture, ChoosesTheFormatByExtension) {
  const test::CylinderScene scene;
  const auto dir = temp_dir("formats");
  std::filesystem::create_directories(dir);
  write_picture(scene.cloud, scene.skeleton, nullptr, PictureOptions{}, (dir / "a.svg").string());
  write_picture(scene.cloud, scene.skeleton, nullptr, PictureOptions{}, (dir / "a.PNG").string());
  EXPECT_EQ(slurp(dir / "a.svg").rfind("<?xml", 0), 0u);
  EXPECT_EQ(slurp(dir / "a.PNG").substr(1, 3), "PNG");
  EXPECT_THROW(write_picture(scene.cloud, scene.skeleton, nullptr, PictureOptions{},
                             (dir / "a.jpg").string()),
               Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.jpg"));
  std::filesystem::remove_all(dir);
}

TEST(WriteStagePictures, WritesTheFourStagesOfFigure4) {
  const test::CylinderScene scene;
  PointValues values;
  for (const Vec3& p : scene.cloud.points) {
    values.distance.push_back(p.z);
    values.level.push_back(static_cast<std::int32_t>(p.z));
    values.node.push_back(static_cast<std::int32_t>(2 * p.z));
  }
  const auto dir = temp_dir("stages") / "deeper";
  const std::vector<std::string> paths =
      write_stage_pictures(scene.cloud, scene.skeleton, values, PictureOptions{}, dir.string());
  ASSERT_EQ(paths.size(), 4u);
  EXPECT_EQ(std::filesystem::path(paths[0]).filename(), "1-distance-map.svg");
  EXPECT_EQ(std::filesystem::path(paths[3]).filename(), "4-linked-centroids.svg");
  const std::string distance = slurp(paths[0]);
  const std::string levels = slurp(paths[1]);
  const std::string sections = slurp(paths[2]);
  const std::string linked = slurp(paths[3]);
  EXPECT_EQ(distance.find("class=\"skeleton\""), std::string::npos);
  EXPECT_NE(distance.find("stroke=\"#440154\""), std::string::npos);  // viridis' low end
  EXPECT_NE(distance.find("stroke=\"#fde725\""), std::string::npos);  // and its high end
  EXPECT_NE(levels.find("stroke=\"#1f77b4\""), std::string::npos);
  EXPECT_NE(sections.find("class=\"nodes\""), std::string::npos);
  EXPECT_NE(linked.find("class=\"skeleton\""), std::string::npos);
  EXPECT_NE(linked.find("stroke=\"#c8c8c8\""), std::string::npos);
  std::filesystem::remove_all(temp_dir("stages"));
}

TEST(WriteStagePictures, MismatchedValuesWriteNothing) {
  const test::CylinderScene scene;
  PointValues values;
  values.distance.assign(scene.cloud.size(), 1.0);
  values.level.assign(scene.cloud.size(), 0);
  values.node.assign(3, 0);  // too few
  const auto dir = temp_dir("bad");
  EXPECT_THROW(
      write_stage_pictures(scene.cloud, scene.skeleton, values, PictureOptions{}, dir.string()),
      Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace geoskel
