#pragma once

#include <span>

#include "geoskel/vec3.hpp"

namespace geoskel::detail {

struct SectionCylinder {
  Vec3 centre;          ///< the axis point nearest to the barycenter the fit was asked about
  Vec3 axis;            ///< unit direction of the axis
  double radius = 0.0;  ///< the cylinder's radius
  bool fitted = false;  ///< false: the points do not look like a piece of a tube
};

/// A least-squares cylinder through a stretch of tube (a section and its neighbours along the
/// chain), started from the circle across `axis_guess`. `barycenter` and `spread` are those of
/// the section the centre is wanted for.
SectionCylinder fit_section_cylinder(std::span<const Vec3> points, Vec3 barycenter, double spread,
                                     Vec3 axis_guess);

}  // namespace geoskel::detail
