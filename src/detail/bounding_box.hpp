#pragma once

// The axis-aligned bounding box of a set of points.

#include <algorithm>
#include <span>

#include "geoskel/vec3.hpp"

namespace geoskel::detail {

struct Bounds {
  Vec3 low;
  Vec3 high;
};

/// The smallest box that holds the points; the point (0, 0, 0) for none.
inline Bounds bounding_box(std::span<const Vec3> points) {
  Bounds box;
  if (points.empty()) return box;
  box.low = box.high = points[0];
  for (const Vec3& p : points) {
    box.low = {std::min(box.low.x, p.x), std::min(box.low.y, p.y), std::min(box.low.z, p.z)};
    box.high = {std::max(box.high.x, p.x), std::max(box.high.y, p.y), std::max(box.high.z, p.z)};
  }
  return box;
}

}  // namespace geoskel::detail
