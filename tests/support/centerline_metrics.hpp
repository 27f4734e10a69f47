#pragma once

#include <cstddef>
#include <string>

#include "geoskel/skeleton.hpp"
#include "support/centerline.hpp"

namespace geoskel::test {

/// How well a skeleton follows a known centerline. Distances are in units of the truth's local
/// radius r (the radius interpolated at the nearest point of the truth), so 0.5 means "half a
/// tube radius off", whatever the shape's scale.
///
/// The skeleton is read as its edges (node -> parent, straight), cut into pieces no longer than
/// 0.1 x the truth's radius nearest to either end node; each piece's midpoint is a sample
/// standing for the piece's length. A lone node (no parent, no children) is one point sample
/// weighing as much as one such piece (0.1 x the truth radius near it). The truth is sampled
/// the same way, by its own radii. A parent
/// index outside [0, size) or equal to the node's own is read as "no parent".
///
/// With an empty skeleton every distance-like field is +infinity, coverage and spurious_share
/// are 0 and the counts are 0.
struct SkeletonScore {
  double mean_distance_r = 0.0;  ///< length-weighted mean distance of the skeleton to the truth
  double p95_distance_r = 0.0;   ///< length-weighted 95th percentile of that distance
  double max_distance_r = 0.0;   ///< over the samples and the nodes themselves
  double coverage = 0.0;         ///< share of the truth's length within 1 r of the skeleton, [0, 1]
  double spurious_share = 0.0;   ///< share of the skeleton's length farther than 1.5 r, [0, 1]
  std::size_t branch_nodes = 0;  ///< skeleton nodes of degree >= 3 (undirected)
  std::size_t endpoints = 0;     ///< skeleton nodes of degree <= 1 (a lone node counts once)
  std::size_t truth_branch_nodes = 0;  ///< truth_branch_node_count(truth)
  std::size_t truth_endpoints = 0;     ///< truth_endpoint_count(truth)
  /// Mean over the truth's branch nodes of the distance to the nearest skeleton branch node,
  /// in the truth radius there. 0 when the truth has no branch node; +infinity when the truth
  /// has some and the skeleton none.
  double branch_position_error_r = 0.0;
  /// Mean over skeleton nodes of |r_skeleton - r_truth| / r_truth, r_truth taken at the
  /// nearest point of the truth.
  double radius_error = 0.0;
};

/// Scores `skeleton` against `truth` (see SkeletonScore). Nearest-point queries go through a
/// uniform grid, so 10^4 nodes against 10^4 vertices take milliseconds.
/// Throws std::invalid_argument when the truth is empty or has a non-positive radius.
SkeletonScore score_skeleton(const Skeleton& skeleton, const Centerline& truth);

/// Degree of every skeleton node in the undirected graph: children + (valid parent).
std::vector<std::size_t> skeleton_degrees(const Skeleton& skeleton);

/// One line for test failure messages, e.g.
/// "mean 0.12r p95 0.31r max 0.80r coverage 98.5% spurious 0.4% branches 1/1 ends 3/3
///  branch-err 0.40r radius-err 5.1%" (skeleton/truth for the counts).
std::string format_score(const SkeletonScore& score);

}  // namespace geoskel::test
