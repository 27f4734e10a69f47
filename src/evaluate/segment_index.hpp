#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "evaluate/box_grid.hpp"
#include "geoskel/vec3.hpp"

namespace geoskel::evaluate {

/// A straight piece of a polyline tree with a radius at each end (linear in between).
/// a == b is allowed: a point sample.
struct RadiusSegment {
  Vec3 a;
  Vec3 b;
  double radius_a = 0.0;
  double radius_b = 0.0;
};

/// The point of a segment set nearest to a query point.
struct NearestOnSegment {
  std::uint32_t segment = BoxGrid::npos;  ///< npos when the index is empty
  double t = 0.0;                         ///< position along the segment, 0 at a, 1 at b
  double distance = 0.0;                  ///< Euclidean; +inf when the index is empty
  double radius = 0.0;                    ///< radius interpolated at t
};

/// Parameter in [0, 1] of the point of segment [a, b] nearest to p (0 for a point segment).
// Inline: the grid searches of the scores call it for every candidate segment of every query.
inline double closest_parameter(Vec3 a, Vec3 b, Vec3 p) {
  const Vec3 axis = b - a;
  const double length_squared = dot(axis, axis);
  if (!(length_squared > 0.0)) return 0.0;
  return std::clamp(dot(p - a, axis) / length_squared, 0.0, 1.0);
}

/// Euclidean distance from p to segment [a, b].
inline double distance_to_segment(Vec3 a, Vec3 b, Vec3 p) {
  return distance(p, lerp(a, b, closest_parameter(a, b, p)));
}

/// Nearest-segment queries over a fixed set of segments, on a uniform grid (see BoxGrid).
/// Long segments are split into grid-sized pieces so that no box covers many empty cells.
/// cell_size should be about the typical query distance (the tube radius for centerlines).
/// Ties are broken toward the lower segment index. Read-only after construction.
class SegmentIndex {
 public:
  SegmentIndex(std::vector<RadiusSegment> segments, double cell_size);

  NearestOnSegment nearest(Vec3 p) const;
  const std::vector<RadiusSegment>& segments() const { return segments_; }

 private:
  std::vector<RadiusSegment> segments_;
  BoxGrid grid_;
};

}  // namespace geoskel::evaluate
