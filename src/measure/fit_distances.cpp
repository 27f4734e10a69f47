// Distance from every input point to the skeleton's tube surface, in local radii.

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/median.hpp"
#include "evaluate/box_grid.hpp"
#include "evaluate/segment_index.hpp"
#include "geoskel/error.hpp"
#include "geoskel/fit_score.hpp"
#include "measure/usable_radii.hpp"

namespace geoskel {
namespace {

using evaluate::Box;
using evaluate::BoxGrid;
using evaluate::RadiusSegment;

/// The frusta of the model: one per edge, and a ball (a point segment) per lone node.
std::vector<RadiusSegment> model_segments(const Skeleton& skeleton,
                                          const std::vector<double>& radii) {
  std::vector<RadiusSegment> segments;
  std::vector<bool> has_edge(skeleton.size(), false);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    if (parent < 0 || static_cast<std::size_t>(parent) >= skeleton.size() ||
        static_cast<std::size_t>(parent) == i)
      continue;
    const auto p = static_cast<std::size_t>(parent);
    segments.push_back(
        {skeleton.nodes[p].position, skeleton.nodes[i].position, radii[p], radii[i]});
    has_edge[i] = has_edge[p] = true;
  }
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (has_edge[i]) continue;
    const Vec3 p = skeleton.nodes[i].position;
    segments.push_back({p, p, radii[i], radii[i]});
  }
  return segments;
}

/// Each segment cut into pieces no longer than a cell or its radius, whichever is larger, each
/// piece's box grown by the larger radius at its ends: the box then holds every ball
/// B(q, r(t)) of the piece, which is what makes d - r(t) a valid distance for the grid's early
/// stop (see fit_distances). Pieces of a fat segment are as long as they are wide: cut at
/// the cell size instead, their boxes would overlap each other many times over, and a few
/// fat segments could list tens of millions of (cell, piece) pairs (a fuzzed case did).
BoxGrid frustum_grid(const std::vector<RadiusSegment>& segments, double cell) {
  std::vector<Box> boxes;
  std::vector<std::uint32_t> owners;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const RadiusSegment& s = segments[i];
    const double piece = std::max(cell, std::max(s.radius_a, s.radius_b));
    const double pieces = std::ceil(distance(s.a, s.b) / piece);
    const auto count = static_cast<std::size_t>(std::clamp(pieces, 1.0, 1e6));
    for (std::size_t k = 0; k < count; ++k) {
      const double t0 = static_cast<double>(k) / static_cast<double>(count);
      const double t1 = static_cast<double>(k + 1) / static_cast<double>(count);
      const Vec3 a = lerp(s.a, s.b, t0);
      const Vec3 b = lerp(s.a, s.b, t1);
      const double grow = std::max(s.radius_a + (s.radius_b - s.radius_a) * t0,
                                   s.radius_a + (s.radius_b - s.radius_a) * t1);
      const Vec3 g{grow, grow, grow};
      boxes.push_back({Vec3{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)} - g,
                       Vec3{std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)} + g});
      owners.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return BoxGrid(boxes, owners, cell);
}

/// The typical radius, but no finer than 1/2048 of the skeleton's extent: a degenerate skeleton
/// (radii at rounding level along a line of points) would otherwise be cut into 10^8 pieces.
double cell_size(const std::vector<RadiusSegment>& segments, double typical_radius) {
  Vec3 lo = segments.front().a;
  Vec3 hi = lo;
  for (const RadiusSegment& s : segments) {
    for (const Vec3 p : {s.a, s.b}) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  return std::max(typical_radius, norm(hi - lo) / 2048.0);
}

struct SurfaceDistance {
  double signed_distance;  // d - r(t), cloud units
  double radius;           // r(t)
};

SurfaceDistance to_surface(const RadiusSegment& s, Vec3 p) {
  const double t = evaluate::closest_parameter(s.a, s.b, p);
  const double radius = s.radius_a + (s.radius_b - s.radius_a) * t;
  return {distance(p, lerp(s.a, s.b, t)) - radius, radius};
}

}  // namespace

std::vector<double> fit_distances(const PointCloud& cloud, const Skeleton& skeleton) {
  if (skeleton.empty()) {
    throw Error(ErrorKind::kBadGeometry, "fit_distances: the skeleton is empty");
  }
  const std::vector<double> radii = detail::usable_radii(skeleton, "fit_distances");
  const std::vector<RadiusSegment> segments = model_segments(skeleton, radii);
  std::vector<double> sorted_radii = radii;
  const BoxGrid grid =
      frustum_grid(segments, cell_size(segments, detail::median_in_place(sorted_radii)));

  // The grid's search needs a distance that is never below the Euclidean distance to the
  // owner's boxes. d - r(t) is not below it outside the boxes (the ball B(q, r(t)) lies in
  // them), and it is negative only inside them: then the point's own cell, which the search
  // visits first, lists the owner, so no inside candidate is missed.
  const auto signed_distance = [&segments](std::uint32_t i, Vec3 p) {
    return to_surface(segments[i], p).signed_distance;
  };
  std::vector<double> out(cloud.size(), std::numeric_limits<double>::quiet_NaN());
  const auto count = static_cast<std::int64_t>(cloud.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < count; ++i) {
    const Vec3 p = cloud.points[static_cast<std::size_t>(i)];
    if (!is_finite(p)) continue;
    const std::uint32_t best = grid.nearest(p, signed_distance).first;
    if (best == BoxGrid::npos) continue;
    const SurfaceDistance d = to_surface(segments[best], p);
    out[static_cast<std::size_t>(i)] = d.signed_distance / d.radius;
  }
  return out;
}

}  // namespace geoskel
