#pragma once

// Whether the pieces of one section are rings of distinct tubes (a section that straddles two
// close branches) or pieces of one tube's ring (cut by a hole, by noise, by a thin band).

#include <cstdint>
#include <span>
#include <vector>

#include "geoskel/vec3.hpp"
#include "sections/fit_section_circle.hpp"

namespace geoskel::detail {

/// One piece of a section: its crossings (indices into the level), about
/// kMaxRingTestPoints of their positions, and the circle through those.
struct RingPiece {
  std::vector<std::uint32_t> crossings;
  std::vector<Vec3> points;
  SectionCircle circle;
};

/// The circle through the points (fit_section_circle about their barycenter).
SectionCircle circle_through(std::span<const Vec3> points);

/// Whether the points go most of the way round their trusted circle: no gap wider than a
/// third of the circle. A tube's whole ring does; an arc of a ring, or a ring seen from one
/// side, does not.
bool is_whole_ring(std::span<const Vec3> points, const SectionCircle& circle);

/// Whether neither piece's points lie on the other's circle: the rings of two tubes rather
/// than two pieces of one.
bool rings_apart(const RingPiece& a, const RingPiece& b);

}  // namespace geoskel::detail
