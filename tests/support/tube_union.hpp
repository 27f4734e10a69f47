#pragma once

#include <cstddef>
#include <vector>

#include "geoskel/vec3.hpp"
#include "support/box_grid.hpp"
#include "support/centerline.hpp"
#include "support/deterministic_random.hpp"

namespace geoskel::test {

/// A candidate point on the surface of one part of a tube union.
struct SurfaceCandidate {
  Vec3 position;
  Vec3 normal;          ///< outward unit normal of the part at position
  double radius = 0.0;  ///< tube radius there (the noise scale)
  bool in_part = true;  ///< false when the proposal fell outside its part's own surface
};

/// The solid swept by a ball of the local radius along a Centerline, as a union of parts:
///  - a cone per edge: points whose foot on the edge's line falls inside the edge (0 <= t <= 1)
///    and whose distance to the axis is below the radius interpolated at t;
///  - a wedge per vertex: the ball of the vertex's radius, restricted to the points behind the
///    planes through the vertex normal to each incident edge. At a bend it fills the gap on the
///    outer side between two cones; at a tip it is the hemispherical cap.
/// Wedges exist at vertices of degree >= 2, and at degree <= 1 only when the tips are capped.
///
/// Why not simply balls at every vertex (capsules)? With tapered tubes and dense vertices, a
/// vertex's ball swallows the neighbouring cone surface and the union becomes a string of beads
/// whose surface is almost all sphere. For a constant radius the two definitions agree exactly.
class TubeUnion {
 public:
  TubeUnion(const Centerline& centerline, bool cap_tips);

  /// Sum of the areas from which sample_candidate proposes points (>= the surface area: parts
  /// overlap and the caps at junctions propose a whole sphere).
  double proposal_area() const { return cumulative_area_.empty() ? 0.0 : cumulative_area_.back(); }

  /// One point drawn uniformly by area from the union of the parts' surfaces (overlaps
  /// included). Accept it only if in_part and !strictly_inside(position): the accepted points are
  /// then uniform on the union's surface.
  SurfaceCandidate sample_candidate(DeterministicRandom& random) const;

  /// True when p lies inside some part by more than tolerance x that part's radius.
  bool strictly_inside(Vec3 p, double tolerance = 1e-6) const;

  /// min over parts of (distance to the part's axis or centre / its radius - 1): 0 on the
  /// surface, negative inside, positive outside. Only parts whose box (the part grown by its
  /// radius) contains p count, so it is exact near the surface and +inf far from it.
  double relative_clearance(Vec3 p) const;

  /// Axis-aligned bounds of the solid.
  const Box& bounds() const { return bounds_; }

 private:
  struct Cone {
    Vec3 a;
    Vec3 b;
    double radius_a;
    double radius_b;
  };
  enum class WedgeShape { hemisphere, lune, sphere };
  struct Wedge {
    Vec3 center;
    double radius;
    std::size_t first_direction;  // into directions_: unit vectors along each incident edge
    std::size_t direction_count;
    WedgeShape shape;
    Vec3 lune_middle;  // lune: the direction halfway across the lune
    Vec3 lune_axis;    // lune: the line where the two planes meet
    double lune_angle;
  };

  void add_wedge(const Centerline& centerline, std::size_t vertex,
                 const std::vector<std::vector<std::size_t>>& neighbors);
  double cone_clearance(const Cone& cone, Vec3 p) const;
  double wedge_clearance(const Wedge& wedge, Vec3 p) const;
  double part_clearance(std::size_t part, Vec3 p) const;
  SurfaceCandidate sample_cone(const Cone& cone, DeterministicRandom& random) const;
  SurfaceCandidate sample_wedge(const Wedge& wedge, DeterministicRandom& random) const;

  std::vector<Cone> cones_;
  std::vector<Wedge> wedges_;
  std::vector<Vec3> directions_;
  std::vector<double> cumulative_area_;  // parts in order: cones, then wedges
  Box bounds_;
  BoxGrid grid_;
};

}  // namespace geoskel::test
