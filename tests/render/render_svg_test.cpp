#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "geoskel/render.hpp"
#include "render/render_test_shapes.hpp"

namespace geoskel {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(RenderSvg, ThreeViewsWithPointsSkeletonAndBranchNodes) {
  const test::Centerline y = test::y_junction(4.0, 4.0, 0.6, 0.5);
  test::SampleOptions sample;
  sample.point_count = 3000;
  const PointCloud cloud = test::sample_tube_surface(y, sample);
  const std::string svg = render_svg(cloud, test::skeleton_of(y), nullptr, PictureOptions{});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1200\" height=\"400\""),
            std::string::npos);
  EXPECT_EQ(count(svg, "<g class=\"view\""), 3u);
  EXPECT_EQ(count(svg, "</g>"), 3u);
  EXPECT_EQ(count(svg, "class=\"skeleton\""), 3u);
  EXPECT_EQ(count(svg, "class=\"branch\""), 3u);  // one branch node, three views
  // Every point in every view, less those on a pixel already drawn in their colour.
  EXPECT_LE(count(svg, "h0"), 3u * 3000);
  EXPECT_GE(count(svg, "h0"), 3u * 1500);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  // Light points, dark skeleton, red branch nodes.
  EXPECT_NE(svg.find("class=\"points\" stroke=\"#c8c8c8\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"skeleton\" fill=\"none\" stroke=\"#202020\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"branch\" fill=\"#d01c1c\""), std::string::npos);
}

TEST(RenderSvg, TheSkeletonPathRunsAlongTheProjectedAxis) {
  const test::CylinderScene scene;
  const std::string svg = render_svg(scene.cloud, scene.skeleton, nullptr, PictureOptions{});
  // Front view: every skeleton vertex on the view's centre column x = 200, rows 50..350.
  const std::size_t at = svg.find("class=\"skeleton\"");
  const std::size_t d = svg.find(" d=\"", at);
  const std::string path = svg.substr(d + 4, svg.find('"', d + 4) - d - 4);
  const std::regex vertex("[ML]([-0-9.]+) ([-0-9.]+)");
  std::size_t vertices = 0;
  for (auto it = std::sregex_iterator(path.begin(), path.end(), vertex);
       it != std::sregex_iterator(); ++it) {
    EXPECT_NEAR(std::stod((*it)[1]), 200.0, 0.5);
    EXPECT_GE(std::stod((*it)[2]), 49.5);
    EXPECT_LE(std::stod((*it)[2]), 350.5);
    ++vertices;
  }
  EXPECT_EQ(vertices, 2 * (scene.skeleton.size() - 1));
}

TEST(RenderSvg, SubsamplesPointsAndIsDeterministic) {
  const test::CylinderScene scene;
  PictureOptions options;
  options.max_svg_points = 500;
  options.caption = "a <caption>";
  const std::string svg = render_svg(scene.cloud, scene.skeleton, nullptr, options);
  EXPECT_LE(count(svg, "h0"), 3u * 500);
  EXPECT_GE(count(svg, "h0"), 3u * 400);
  EXPECT_NE(svg.find("a &lt;caption&gt;"), std::string::npos);
  EXPECT_EQ(svg, render_svg(scene.cloud, scene.skeleton, nullptr, options));
}

}  // namespace
}  // namespace geoskel
