#pragma once

#include <optional>
#include <span>
#include <utility>

#include "geoskel/vec3.hpp"

namespace geoskel::detail {

struct SectionCircle {
  Vec3 centre;
  double radius = 0.0;  ///< median distance of the points to the centre
  bool fitted = false;  ///< false: the fit was not trusted and centre is the barycenter
};

/// The plane of the points' two widest directions about their barycenter, as two unit vectors.
std::pair<Vec3, Vec3> best_fit_plane(std::span<const Vec3> points, Vec3 barycenter);

/// The unit vector along the points' widest spread about their mean (either sign); nothing
/// where they do not spread at all.
std::optional<Vec3> principal_direction(std::span<const Vec3> points);

/// The median distance of the points to `to`: the spread of a section about its barycenter that
/// the fits below compare their radius with (0 for no points).
double median_distance(std::span<const Vec3> points, Vec3 to);

/// A least-squares circle through a section's points, in their best-fit plane; falls back to
/// the barycenter and `spread` when the points do not look like an arc of a tube.
SectionCircle fit_section_circle(std::span<const Vec3> points, Vec3 barycenter, double spread);

/// The least-squares circle of the points projected along `axis`, whatever it looks like
/// (radius 0 and not fitted where the points are degenerate).
SectionCircle circle_across(std::span<const Vec3> points, Vec3 barycenter, Vec3 axis);

/// circle_across, trusted only where the points look like an arc of the tube seen along the
/// axis (radius up to 3x their spread, centre within a radius of the barycenter, points within
/// 6 % of it); the barycenter and `spread` otherwise.
SectionCircle fit_circle_across(std::span<const Vec3> points, Vec3 barycenter, double spread,
                                Vec3 axis);

/// The median distance of the points from the circle, seen along `axis` (each point's distance
/// from the line through the centre along `axis`, less the radius, in absolute value); 0 for
/// no points.
double median_deviation_across(std::span<const Vec3> points, const SectionCircle& circle,
                               Vec3 axis);

}  // namespace geoskel::detail
