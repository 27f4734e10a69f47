#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "geoskel/vec3.hpp"
#include "support/centerline.hpp"

// Synthetic tubular shapes with a known centerline: the ground truth of the correctness tests
// and of the quality benchmark. Everything here is deterministic given the seed, on every
// standard library (see DeterministicRandom).

namespace geoskel::test {

/// How to sample a shape's surface.
struct SampleOptions {
  std::size_t point_count = 20000;  ///< exact number of points returned
  std::uint64_t seed = 1;           ///< same seed, same bytes
  double noise = 0.0;    ///< Gaussian sigma along the surface normal, as a fraction of the local
                         ///< radius (0.05: sigma = 5% of r)
  bool cap_tips = true;  ///< hemispherical caps at every tip (degree-1 vertex, the root
                         ///< included): a closed surface. false leaves open tube ends.
  double outlier_fraction = 0.0;  ///< share of point_count drawn uniformly in the shape's
                                  ///< bounding box instead of on the surface, in [0, 1]
  /// Uneven density: along density_axis the density grows exponentially from the low end of
  /// the centerline (projected on the axis) to the high end, density_ratio times denser there.
  /// 1 = uniform by area. >= 1.
  double density_ratio = 1.0;
  Vec3 density_axis{0, 0, 1};  ///< unit vector
  /// Planar scan (CT contours): > 0 keeps points only on the planes normal to slice_axis at
  /// k x slice_spacing (cloud units), as from parallel cross-sections; 0 = off. The spacing
  /// that makes the in-slice spacing a given share of it is planar_scan_spacing().
  double slice_spacing = 0.0;
  Vec3 slice_axis{0, 0, 1};  ///< unit vector
  /// Holes: hole_count patches of the surface left unsampled, each the points closer than
  /// hole_radius x the local tube radius to a centre drawn on the surface (surface_holes()).
  std::size_t hole_count = 0;
  double hole_radius = 0.6;
  /// One-sided scan, as from a single scanner far away in this direction: a non-zero vector
  /// keeps only points whose outward normal has a positive component along it (back faces
  /// unseen; other parts of the shape do not occlude). Zero = every side.
  Vec3 view_direction{0, 0, 0};
};

/// A patch of the surface that sample_tube_surface leaves empty.
struct SurfaceHole {
  Vec3 center;    ///< on the surface
  double radius;  ///< Euclidean, cloud units
};

/// The holes that sample_tube_surface cuts for these options: hole_count centres drawn
/// uniformly by area on the surface (from the options' seed, independent of the points).
std::vector<SurfaceHole> surface_holes(const Centerline& centerline, const SampleOptions& options);

/// The slice spacing s at which a planar scan of options.point_count points has an in-slice
/// spacing of s / ratio: s = sqrt(ratio x A' / N), A' the surface area weighted by the sine of
/// the angle between normal and slice_axis (the contour length per unit area is that sine / s),
/// estimated from 20,000 seeded candidates. Every other filter (holes, sides) is ignored.
double planar_scan_spacing(const Centerline& centerline, const SampleOptions& options,
                           double ratio = 10.0);

/// A named shape: its ground-truth centerline and a cloud sampled on its surface.
struct SyntheticShape {
  std::string name;
  Centerline truth;
  PointCloud cloud;
};

/// Points uniform by area on the surface of the union of the tubes around the centerline.
///
/// Each edge sweeps a circle of the radius interpolated along it (a frustum); each vertex where
/// the curve bends or branches adds the part of its ball that the frusta leave uncovered (see
/// TubeUnion), and tips get hemispheres when cap_tips. Candidates are drawn by area from every
/// part, and those strictly inside another part (by more than 1e-6 of its radius) are rejected,
/// so junctions look like the surface of one scanned solid. Then noise moves each point along
/// its normal. Candidates are drawn until exactly point_count points are kept.
/// Throws std::invalid_argument for a centerline with a non-positive radius, a non-finite
/// position or a parent after its child, or options out of range; std::runtime_error if almost
/// every candidate is rejected (a degenerate centerline).
PointCloud sample_tube_surface(const Centerline& centerline, const SampleOptions& options);

/// Centerline and sampled cloud under one name.
SyntheticShape make_synthetic_shape(std::string name, Centerline truth,
                                    const SampleOptions& options);

// Shape builders. Every builder samples its curves densely: consecutive vertices are at most
// 0.1 x the local radius apart (by arc length, hence also by chord). Units are arbitrary;
// the defaults in standard_shapes use a tube radius of about 1.

/// A straight tube along +z from the origin, length `length`. Truth: 0 branch nodes, 2 ends.
Centerline cylinder(double length, double radius);

/// An arc of a torus in the xy plane around the origin: centerline radius major_radius, from
/// angle 0 to `angle` (radians), tube radius tube_radius. Truth: 0 branch nodes, 2 ends.
Centerline bent_tube(double major_radius, double tube_radius, double angle);

/// bent_tube with angle pi.
Centerline half_torus(double major_radius, double tube_radius);

/// A full torus: bent_tube with angle 2 pi, so the last vertex repeats the first. The
/// centerline is a tree, cut open at angle 0 (truth counts say 2 ends); sample it with
/// cap_tips = false, and the two cut ends meet in one closed ring surface.
Centerline torus(double major_radius, double tube_radius);

/// A tube that splits in two and rejoins (an eye, a handle, vessels that merge again): a stem
/// along +z from the origin (stem_length) to a fork, two arms in the xz plane that bulge out to
/// x = +-loop_width / 2 (x = +-w/2 sin(pi u)) and meet again loop_length above the fork, and a
/// second stem (stem_length) on from there. The centerline is a tree: the -x arm ends at the
/// meeting point, where the +x arm goes on into the second stem. Sample it with cap_tips =
/// false (open stem ends) so that the end of the -x arm gets no cap inside the junction.
Centerline eye(double stem_length, double loop_width, double loop_length, double radius);

/// A helix around +z starting at (helix_radius, 0, 0): `turns` turns of height `pitch` each.
/// Keep pitch > 2 x tube_radius or the coils touch. Truth: 0 branch nodes, 2 ends.
Centerline helix(double helix_radius, double pitch, double turns, double tube_radius);

/// A thick trunk along +z from the origin (length trunk_length, radius trunk_radius) with one
/// thin side branch (twig_length, twig_radius) leaving the trunk's axis at mid-height, 50
/// degrees from +z toward +x: thin and thick parts in one shape. Truth: 1 branch node, 3 ends.
Centerline trunk_with_twig(double trunk_length, double trunk_radius, double twig_length,
                           double twig_radius);

/// A stem along +z from the origin (length stem_length), then two arms of length arm_length
/// in the xz plane, at +-half_angle (radians) from the stem's direction, from one junction
/// vertex. Truth: 1 branch node, 3 ends.
Centerline y_junction(double stem_length, double arm_length, double half_angle, double radius);

/// A straight bar along x centred on the origin (length bar_length) with a stem of length
/// stem_length along -z from its middle: a T. Truth: 1 branch node, 3 ends.
Centerline t_junction(double bar_length, double stem_length, double radius);

/// limb_count straight limbs of length limb_length from a centre vertex at the origin, along
/// well-spread 3D directions (a Fibonacci lattice on the sphere, >= 60 degrees apart for
/// limb_count <= 9). Truth: 1 branch node when limb_count >= 3, limb_count ends.
Centerline star(std::size_t limb_count, double limb_length, double radius);

/// Two parallel arms along +z of length arm_length, joined at the bottom by a half-circle bend.
/// The arms' surfaces are `gap` x radius apart (centre lines (2 + gap) x radius apart), so a
/// small gap tests whether a method merges nearby tubes. gap > 0. Truth: 0 branch nodes, 2 ends.
Centerline u_shape(double gap, double radius, double arm_length);

/// Options of random_tree.
struct RandomTreeOptions {
  int depth = 4;                     ///< generations of branches, the trunk included, in [1, 8]
  std::uint64_t seed = 1;            ///< the tree's shape (independent of the sampling seed)
  double root_radius = 1.0;          ///< radius at the base of the trunk
  double tip_radius_ratio = 0.25;    ///< radius at the tips / root_radius (about 4x thinner)
  double min_length_in_radii = 6.0;  ///< each branch's length, in its own starting radius
  double max_length_in_radii = 9.0;
};

/// A branching tree: a trunk along +z from the origin, and at every branch tip 2 or 3 children,
/// down to `depth` generations. Each branch is a smooth random curve (a cubic Bezier that turns
/// by up to 20 degrees), leaving its parent's tip at 30 to 50 degrees from the parent's
/// direction, so any two branches at a junction are >= 25 degrees apart. The radius shrinks
/// continuously (geometrically with the generation) from root_radius to
/// tip_radius_ratio x root_radius. Children that would come within 1.15 x the sum of the radii
/// of another branch are redrawn; a tip where fewer than 2 fit after 10 tries stays a tip, so
/// count the truth with truth_branch_node_count rather than assuming a full tree.
Centerline random_tree(const RandomTreeOptions& options);

/// The standard set, each sampled with `points` points from a seed derived from `seed` and the
/// shape's position: cylinder(10, 1), half_torus(4, 1), helix(3, 4, 2, 0.6),
/// y_junction(6, 6, 35 deg, 1), t_junction(12, 6, 1), star(5, 6, 1), u_shape(1, 1, 8) and
/// random_tree({}) (depth 4, tree seed 1: the seed changes the sampling, never the shapes, so
/// scores stay comparable across seeds), in that order, named after their builders.
std::vector<SyntheticShape> standard_shapes(std::size_t points, std::uint64_t seed);

}  // namespace geoskel::test
