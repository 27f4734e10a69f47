#include <gtest/gtest.h>

#include <cstdlib>

#include "geoskel/error.hpp"
#include "geoskel/render.hpp"
#include "render/render_test_shapes.hpp"

namespace geoskel {
namespace {

bool is_dark(const RgbImage& image, int x, int y) {
  const std::uint8_t* p = &image.rgb[3 * (static_cast<std::size_t>(y) * image.width + x)];
  return p[0] < 80 && p[1] < 80 && p[2] < 80;
}

bool is_light_point(const RgbImage& image, int x, int y) {
  const std::uint8_t* p = &image.rgb[3 * (static_cast<std::size_t>(y) * image.width + x)];
  return p[0] == 200 && p[1] == 200 && p[2] == 200;
}

TEST(RenderImage, TheSkeletonIsDarkAlongTheProjectedAxisOnly) {
  const test::CylinderScene scene;
  const RgbImage image = render_image(scene.cloud, scene.skeleton, nullptr, PictureOptions{});
  ASSERT_EQ(image.width, 1200);
  ASSERT_EQ(image.height, 400);
  // The capped tube spans z = -1 to 11, so 30 pixels to the unit. Front (x, z) and side (y, z)
  // views: the axis is the vertical line through the view's centre, from z = 0 to 10 (rows
  // 200 -+ 150); the top view (x, y) sees it as a dot.
  for (const int centre : {200, 600}) {
    int on_axis = 0;
    for (int y = 52; y <= 348; ++y) on_axis += is_dark(image, centre, y) ? 1 : 0;
    EXPECT_GE(on_axis, 295) << "view centred at " << centre;
    EXPECT_FALSE(is_dark(image, centre, 40));  // beyond the tip
  }
  int stray = 0;
  int light_beside = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const int view_centre = 200 + 400 * (x / 400);
      const bool near_axis = x / 400 < 2 ? std::abs(x - view_centre) <= 3
                                         : std::abs(x - 1000) <= 5 && std::abs(y - 200) <= 5;
      if (is_dark(image, x, y) && !near_axis) ++stray;
      if (x / 400 < 2 && std::abs(x - view_centre) >= 10 && std::abs(x - view_centre) <= 29 &&
          is_light_point(image, x, y))
        ++light_beside;
    }
  EXPECT_EQ(stray, 0);
  EXPECT_GT(light_beside, 1000);  // the tube's points beside the axis, on both sides
}

TEST(RenderImage, BranchNodesAreRedDiscs) {
  const test::Centerline y = test::y_junction(4.0, 4.0, 0.6, 0.5);
  test::SampleOptions sample;
  sample.point_count = 3000;
  const PointCloud cloud = test::sample_tube_surface(y, sample);
  const RgbImage image = render_image(cloud, test::skeleton_of(y), nullptr, PictureOptions{});
  int red = 0;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3)
    red += image.rgb[i] == 208 && image.rgb[i + 1] == 28 && image.rgb[i + 2] == 28 ? 1 : 0;
  EXPECT_GT(red, 3 * 20);  // one disc of radius 3.5 px in each of the three views
  EXPECT_LT(red, 3 * 60);
}

TEST(RenderImage, ColoursByValueNeedTheValues) {
  const test::CylinderScene scene;
  PictureOptions options;
  options.colouring = PointColouring::kDistance;
  EXPECT_THROW(render_image(scene.cloud, scene.skeleton, nullptr, options), Error);
  options.view_size = 10;
  options.colouring = PointColouring::kLight;
  EXPECT_THROW(render_image(scene.cloud, scene.skeleton, nullptr, options), Error);
}

}  // namespace
}  // namespace geoskel
