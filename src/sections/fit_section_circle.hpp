#pragma once

#include <span>

#include "geoskel/vec3.hpp"

namespace geoskel::detail {

struct SectionCircle {
  Vec3 centre;
  double radius = 0.0;  ///< median distance of the points to the centre
  bool fitted = false;  ///< false: the fit was not trusted and centre is the barycenter
};

/// A least-squares circle through a section's points, in their best-fit plane; falls back to
/// the barycenter and `spread` when the points do not look like an arc of a tube.
SectionCircle fit_section_circle(std::span<const Vec3> points, Vec3 barycenter, double spread);

/// The same fit with a looser limit on its radius against the spread of the points: an arc
/// shorter than about 155 degrees has a radius over 1.6 times that spread. Only trusted where
/// its neighbours along the tube agree (see fit_arcs_along_chains).
SectionCircle fit_section_arc(std::span<const Vec3> points, Vec3 barycenter, double spread);

}  // namespace geoskel::detail
