// `geoskel view`, `geoskel render` and `geoskel extract --view --stages`.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_test_fixture.hpp"
#include "geoskel/view.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel::test {
namespace {

class PictureCliTest : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    SampleOptions options;
    options.point_count = 3000;
    const PointCloud cloud = sample_tube_surface(y_junction(4.0, 4.0, 0.6, 0.5), options);
    std::string text;
    for (const Vec3& p : cloud.points)
      text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    write("y.xyz", text);
    ASSERT_EQ(run("extract " + path("y.xyz") + " -o " + path("y.swc") + " --labels " +
                  path("labels.ply") + " -q"),
              0)
        << stderr_;
  }
};

TEST_F(PictureCliTest, ViewNeverReplacesItsInputs) {
  const std::string before = slurp(path("y.swc"));
  EXPECT_EQ(run("view " + path("y.xyz") + " " + path("y.swc") + " -o " + path("y.swc")), 2);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_EQ(slurp(path("y.swc")), before);
  EXPECT_EQ(run("render " + path("y.xyz") + " " + path("y.swc") + " -o " + path("y.xyz")), 2);
}

TEST_F(PictureCliTest, ViewWritesOnePageOrSaysWhyNot) {
  const int status = run("view " + path("y.xyz") + " " + path("y.swc") + " -o " + path("v.html"));
  if (!view_page_available()) {
    EXPECT_EQ(status, 1);
    EXPECT_NE(stderr_.find("install_dependencies.sh"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(path("v.html")));
    return;
  }
  ASSERT_EQ(status, 0) << stderr_;
  const std::string page = slurp(path("v.html"));
  EXPECT_NE(page.find("\"pointCount\": 3000"), std::string::npos);
  EXPECT_NE(page.find("distance along the skeleton"), std::string::npos);
  // From the labels PLY the page colours by the run's geodesic distance.
  ASSERT_EQ(run("view " + path("labels.ply") + " " + path("y.swc") + " -o " + path("l.html")), 0);
  EXPECT_NE(slurp(path("l.html")).find("\"distanceName\": \"geodesic distance\""),
            std::string::npos);
}

TEST_F(PictureCliTest, RenderWritesSvgAndPng) {
  ASSERT_EQ(run("render " + path("y.xyz") + " " + path("y.swc") + " -o " + path("p.svg")), 0)
      << stderr_;
  ASSERT_EQ(
      run("render " + path("y.xyz") + " " + path("y.swc") + " -o " + path("p.png") + " --size 100"),
      0)
      << stderr_;
  EXPECT_NE(slurp(path("p.svg")).find("class=\"skeleton\""), std::string::npos);
  EXPECT_EQ(slurp(path("p.png")).substr(1, 3), "PNG");
}

TEST_F(PictureCliTest, StagesNeedLabelsAndComeFromExtractOrALabelsPly) {
  EXPECT_EQ(run("render " + path("y.xyz") + " " + path("y.swc") + " --stages " + path("s")), 1);
  EXPECT_EQ(lines_of_stderr(), 1);
  EXPECT_NE(stderr_.find("labels"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path("s")));
  ASSERT_EQ(run("render " + path("labels.ply") + " " + path("y.swc") + " --stages " + path("s") +
                " --stages-format png"),
            0)
      << stderr_;
  EXPECT_TRUE(std::filesystem::exists(path("s/1-distance-map.png")));
  EXPECT_TRUE(std::filesystem::exists(path("s/4-linked-centroids.png")));
  ASSERT_EQ(run("extract " + path("y.xyz") + " -o " + path("e.swc") + " -q --stages " + path("e")),
            0)
      << stderr_;
  for (const char* name : {"1-distance-map", "2-level-sets", "3-sections", "4-linked-centroids"})
    EXPECT_TRUE(std::filesystem::exists(path(std::string("e/") + name + ".svg"))) << name;
}

TEST_F(PictureCliTest, ExtractWritesTheViewPageBesideTheSkeleton) {
  const int status =
      run("extract " + path("y.xyz") + " -o " + path("e.swc") + " -q --view " + path("e.html"));
  if (!view_page_available()) {
    EXPECT_EQ(status, 1);
    EXPECT_FALSE(std::filesystem::exists(path("e.swc")));
    return;
  }
  ASSERT_EQ(status, 0) << stderr_;
  const std::string page = slurp(path("e.html"));
  EXPECT_NE(page.find("\"parameters\""), std::string::npos);
  EXPECT_NE(page.find("\"component 0\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(path("e.swc")));
}

TEST_F(PictureCliTest, AFailedPictureLeavesNoOutputs) {
  write("blocker", "a file where the stages folder should go");
  EXPECT_EQ(
      run("extract " + path("y.xyz") + " -o " + path("f.swc") + " -q --stages " + path("blocker")),
      1);
  EXPECT_EQ(lines_of_stderr(), 1);
  EXPECT_FALSE(std::filesystem::exists(path("f.swc")));
}

}  // namespace
}  // namespace geoskel::test
