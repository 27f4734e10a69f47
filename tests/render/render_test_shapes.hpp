// Shapes for the picture tests: a synthetic cylinder along +z with its true axis as skeleton.
#pragma once

#include "geoskel/point_cloud.hpp"
#include "geoskel/skeleton.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel::test {

inline Skeleton skeleton_of(const Centerline& centerline) {
  Skeleton skeleton;
  for (const CenterlineNode& n : centerline.nodes)
    skeleton.nodes.push_back({n.position, n.radius, n.parent, -1, 0});
  return skeleton;
}

/// Length 10, radius 1, 4000 points: at the default view size 36 pixels to the unit.
struct CylinderScene {
  Centerline truth = cylinder(10.0, 1.0);
  PointCloud cloud;
  Skeleton skeleton;
  CylinderScene() {
    SampleOptions options;
    options.point_count = 4000;
    cloud = sample_tube_surface(truth, options);
    skeleton = skeleton_of(truth);
  }
};

}  // namespace geoskel::test
