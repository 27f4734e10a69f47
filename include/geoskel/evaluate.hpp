#pragma once

#include <cstddef>
#include <string>

#include "geoskel/skeleton.hpp"

namespace geoskel {

/// How far a skeleton lies from a reference skeleton (a true or trusted centerline), so that
/// users can score their own data the way geoskel's quality benchmark scores its suite.
///
/// Distances are in units of the reference's local radius r: the radius interpolated at the
/// nearest point of the reference, so 0.5 means "half a tube radius off" whatever the shape's
/// scale. Where the reference has no radii (every node radius 0, as in OBJ polylines) the
/// caller's ScoreOptions::reference_radius is r everywhere; when neither is given r = 1, the
/// distances are in cloud units, and in_reference_radii is false.
///
/// Both skeletons are read as their edges (node -> parent, straight), cut into pieces no longer
/// than 0.1 r at either end; each piece's midpoint is a sample standing for the piece's length.
/// A lone node (no parent, no children) is one point sample weighing 0.1 r. A parent index
/// outside [0, size) or equal to the node's own is read as "no parent".
///
/// With an empty skeleton every distance-like field is +infinity, coverage and spurious_share
/// are 0 and the skeleton's counts are 0.
struct SkeletonScore {
  double mean_distance_r = 0.0;  ///< length-weighted mean distance of the skeleton to the reference
  double p95_distance_r = 0.0;   ///< length-weighted 95th percentile of that distance
  double max_distance_r = 0.0;   ///< over the samples and the nodes themselves
  double coverage = 0.0;  ///< share of the reference's length within 1 r of the skeleton, [0, 1]
  double spurious_share = 0.0;   ///< share of the skeleton's length farther than 1.5 r, [0, 1]
  std::size_t branch_nodes = 0;  ///< skeleton nodes of degree >= 3 (undirected)
  std::size_t endpoints = 0;     ///< skeleton nodes of degree <= 1 (a lone node counts once)
  std::size_t truth_branch_nodes = 0;  ///< reference nodes of degree >= 3
  std::size_t truth_endpoints = 0;     ///< reference nodes of degree 1 (lone nodes: not counted)
  /// Mean over the reference's branch nodes of the distance to the nearest skeleton branch
  /// node, in r there. 0 when the reference has no branch node; +infinity when it has some
  /// and the skeleton none.
  double branch_position_error_r = 0.0;
  /// Mean over skeleton nodes of |r_skeleton - r_reference| / r_reference, r_reference taken at
  /// the nearest point of the reference. NaN when the reference has no radii of its own (a
  /// radius given through ScoreOptions is a scale, not a measurement to compare with).
  double radius_error = 0.0;
  /// True when distances are in the reference's radii (its own or reference_radius); false
  /// when neither exists and they are in cloud units.
  bool in_reference_radii = true;
};

/// Options of score_skeleton.
struct ScoreOptions {
  /// The local radius r of the reference, cloud units. 0 uses the reference's node radii;
  /// > 0 replaces them everywhere (a scale for references without radii).
  double reference_radius = 0.0;
};

/// Scores `skeleton` against `reference` (see SkeletonScore). Reference nodes whose radius is
/// not positive and finite take the median of those that are (when some are). Nearest-point
/// queries go through a uniform grid: 10^4 nodes against 10^4 take milliseconds. Read-only on
/// its inputs, safe to call from several threads. Throws Error(kBadGeometry) when the
/// reference is empty or has a non-finite position, Error(kBadParams) when reference_radius is
/// negative or not finite.
SkeletonScore score_skeleton(const Skeleton& skeleton, const Skeleton& reference,
                             const ScoreOptions& options = {});

/// One line for logs and test failures, e.g.
/// "mean 0.12r p95 0.31r max 0.80r coverage 98.5% spurious 0.4% branches 1/1 ends 3/3
///  branch-err 0.40r radius-err 5.1%" (skeleton/reference for the counts; "u" instead of "r"
/// for cloud units, "radius-err n/a" without reference radii).
std::string format_score(const SkeletonScore& score);

}  // namespace geoskel
