#pragma once

// A scene for the bridge tests: two planar-scanned open tubes side by side.

#include "geoskel/point_cloud.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel::test {

/// Two planar-scanned open tubes along z of radius 1 with a gap of 0.6 between them (the
/// second at x = 2.6), the first half as long: past its last contour the nearest points are on
/// the long one, a plane up and across the gap. Split them at x = 1.3.
inline PointCloud two_planar_tubes_side_by_side() {
  SampleOptions options;
  options.point_count = 8000;
  options.cap_tips = false;
  options.slice_spacing = planar_scan_spacing(cylinder(4.0, 1.0), options, 10.0);
  PointCloud cloud = sample_tube_surface(cylinder(4.0, 1.0), options);
  options.point_count = 16000;
  options.seed = 2;
  for (Vec3 p : sample_tube_surface(cylinder(8.0, 1.0), options).points)
    cloud.points.push_back({p.x + 2.6, p.y, p.z});
  return cloud;
}

}  // namespace geoskel::test
