#include "evaluate/segment_index.hpp"

#include <algorithm>
#include <cmath>

namespace geoskel::evaluate {
namespace {

Box box_of(Vec3 a, Vec3 b) {
  return {{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)},
          {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}};
}

BoxGrid build_grid(const std::vector<RadiusSegment>& segments, double cell_size) {
  std::vector<Box> boxes;
  std::vector<std::uint32_t> owners;
  boxes.reserve(segments.size());
  owners.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& s = segments[i];
    const double length = distance(s.a, s.b);
    const double pieces = std::isfinite(length) ? std::ceil(length / cell_size) : 1.0;
    const auto piece_count = static_cast<std::size_t>(std::clamp(pieces, 1.0, 1e6));
    for (std::size_t k = 0; k < piece_count; ++k) {
      const double t0 = static_cast<double>(k) / static_cast<double>(piece_count);
      const double t1 = static_cast<double>(k + 1) / static_cast<double>(piece_count);
      boxes.push_back(box_of(lerp(s.a, s.b, t0), lerp(s.a, s.b, t1)));
      owners.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return BoxGrid(boxes, owners, cell_size);
}

}  // namespace

SegmentIndex::SegmentIndex(std::vector<RadiusSegment> segments, double cell_size)
    : segments_(std::move(segments)), grid_(build_grid(segments_, cell_size)) {}

NearestOnSegment SegmentIndex::nearest(Vec3 p) const {
  const auto [segment, d] = grid_.nearest(p, [this](std::uint32_t i, Vec3 q) {
    const auto& s = segments_[i];
    return distance_to_segment(s.a, s.b, q);
  });
  NearestOnSegment result;
  result.segment = segment;
  result.distance = d;
  if (segment == BoxGrid::npos) return result;
  const auto& s = segments_[segment];
  result.t = closest_parameter(s.a, s.b, p);
  result.radius = s.radius_a + (s.radius_b - s.radius_a) * result.t;
  return result;
}

}  // namespace geoskel::evaluate
