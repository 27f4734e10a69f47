#pragma once

// Loops of the skeleton: where the level sets of one branch split in two sections that meet
// again further on (a torus, a handle, vessels that rejoin), the parent-linked forest is cut
// open there, and two of its nodes face each other across the cut. This finds those cuts.
//
// Inputs: the final skeleton, the neighborhood graph the skeleton came from, and for every
// graph vertex the index of the skeleton node it belongs to (PointLabels::node in the graph's
// vertex order; -1 for none). Output: the loop edges (a, b), a < b, sorted, each closing one
// independent cycle. Nothing is thrown; a skeleton without loops gives an empty list.

#include <cstdint>
#include <utility>
#include <vector>

#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Thresholds of find_loop_edges. On synthetic shapes of 5k to 60k points, 0 and 5 % noise,
/// the defaults find the loop of every torus with R >= 3 r (9 runs in 12 at R = 2.6 r, none at
/// 2.2 r) and of a tube that splits and rejoins around a loop about 24 r long (5 in 12 at
/// 15 r), and no loop on the tree shapes (cylinder, half torus, helix, Y, T, star, U shapes,
/// trunk with twig, the depth-4 random tree), whose largest path ratio is 1.05; a depth-5 tree
/// at 5k points (twigs thinner than the sampling) gets one spurious loop.
struct LoopOptions {
  /// Two nodes touch along a seam when at least this many graph edges join their points...
  int min_seam_edges = 6;
  /// ...and at least this share of the graph edges leaving the points of either node (its
  /// boundary with every other node): a seam across the whole cross-section (0.38 to 0.54
  /// where fronts meet), not two tubes grazing each other.
  double min_seam_share = 0.25;
  /// The two nodes are at most this many times the sum of their radii apart: their sections'
  /// balls overlap, as on either side of one cut (0.5 to 0.76 where fronts meet).
  double max_gap_ratio = 1.0;
  /// The larger radius of the two is at most this many times the smaller: two sections of one
  /// tube (1.3 to 1.85 where fronts meet, the meeting section being the wider), not a twig
  /// against a section that spans a whole crown (ratios of 7 to 90 on scanned trees).
  double max_radius_ratio = 2.5;
  /// A seam closes a loop when the shortest way between its two nodes along the skeleton
  /// (tree edges and loops already found, by Euclidean edge length) is longer than this many
  /// times their distance plus twice the smaller radius: far apart along the curves, side by
  /// side in space.
  double min_path_ratio = 3.0;
};

/// The loop edges of `skeleton` (see above). Among the node pairs that touch along a seam,
/// the closest pairs are taken first, and a pair is kept only while the skeleton with the
/// loops kept so far still goes the long way round between them, so one seam gives one edge.
std::vector<std::pair<std::int32_t, std::int32_t>> find_loop_edges(
    const Skeleton& skeleton, const NeighborhoodGraph& graph,
    const std::vector<std::int32_t>& vertex_node, const LoopOptions& options = {});

}  // namespace geoskel
