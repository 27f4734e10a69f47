#pragma once

// The radius of every node for the geometric models built on a skeleton (tubes, fit score):
// a skeleton read from a format without radii (OBJ polylines) or with a few zero radii (SWC
// tips) still gives a closed model.

#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

/// Each node's radius where it is positive and finite, the median of those elsewhere. Throws
/// Error(kBadGeometry) naming `who` when no node has a usable radius or a position is not
/// finite. Empty for an empty skeleton.
std::vector<double> usable_radii(const Skeleton& skeleton, const char* who);

}  // namespace geoskel::detail
