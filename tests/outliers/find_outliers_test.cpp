#include "geoskel/outliers.hpp"

#include <gtest/gtest.h>

#include <random>

namespace geoskel {
namespace {

/// A dense grid on the plane z = 0 (spacing 0.1) plus stray points 6 to 10 spacings above it.
PointCloud plane_with_strays(std::size_t strays) {
  PointCloud cloud;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 60; ++j) cloud.points.push_back({0.1 * i, 0.1 * j, 0.0});
  }
  std::mt19937_64 rng(4);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (std::size_t s = 0; s < strays; ++s)
    cloud.points.push_back({6 * u(), 6 * u(), 0.5 + 3 * u()});
  return cloud;
}

TEST(FindOutliers, StrayPointsAboveADenseSurfaceAreFound) {
  const PointCloud cloud = plane_with_strays(10);
  const std::vector<bool> outlier = find_outliers(cloud, {});
  std::size_t on_plane = 0;
  std::size_t strays = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!outlier[i]) continue;
    (i < 3600 ? on_plane : strays) += 1;
  }
  EXPECT_EQ(on_plane, 0u);
  EXPECT_EQ(strays, 10u);
}

TEST(FindOutliers, UnevenButConsistentDensityIsKept) {
  // Spacing grows 4x from one end to the other: nothing is an outlier.
  PointCloud cloud;
  double x = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double step = 0.02 * (1.0 + 3.0 * i / 199.0);
    for (int j = 0; j < 30; ++j)
      cloud.points.push_back({x, 0.05 * j * (1.0 + 3.0 * i / 199.0), 0.0});
    x += step;
  }
  const std::vector<bool> outlier = find_outliers(cloud, {});
  std::size_t count = 0;
  for (bool o : outlier) count += o ? 1 : 0;
  EXPECT_EQ(count, 0u);
}

TEST(FindOutliers, DisabledByAZeroRatio) {
  OutlierOptions off;
  off.local_ratio = 0.0;
  for (bool o : find_outliers(plane_with_strays(10), off)) EXPECT_FALSE(o);
}

}  // namespace
}  // namespace geoskel
