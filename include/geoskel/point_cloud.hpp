#pragma once

#include <vector>

#include "geoskel/vec3.hpp"

namespace geoskel {

/// An unorganized set of points sampled on a surface: X = {x_1, ..., x_m} in the paper.
/// Point i keeps index i through every stage, so per-point outputs line up with the input.
struct PointCloud {
  std::vector<Vec3> points;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

}  // namespace geoskel
