#pragma once

// Measurements of a skeleton, as tree (QSM) and vessel (VMTK) tools report them: the whole
// tree, each branch (see branches.hpp) and each branch node. Lengths, radii, areas and volumes
// are in the skeleton's (the cloud's) units, squared and cubed; angles in degrees.
//
// Definitions:
// - Strahler order: 1 at a branch without child branches; otherwise the largest of its
//   children's, plus 1 when two or more children share that largest order.
// - Radii are the node radii as they are (a node without a positive finite radius counts 0).
// - A branch's outgoing direction at one of its ends is the chord from that end to the point
//   of the branch at arc length 2 r along it (r: the end node's radius; the whole branch when
//   it is shorter; the first edge when r is 0): local, yet not swayed by one node's jitter.
// - The local radius of a branch at one of its ends is the median radius of its nodes within
//   arc length 3 r of that end, the end node itself left out (its radius mixes the branches
//   that meet there); the next node's when none is that close.
// - The angle to the parent is the angle between the child's outgoing direction and the
//   parent's direction of travel through the branch node (0: straight on, 90: at right angles).
// - At a branch node, the angles between branches are between their outgoing directions
//   (the parent's points back along the parent): a symmetric Y of half-angle a has 2a between
//   its arms and 180 - a between stem and arm.
// - Surface area and volume are the sums over every edge of the lateral area and the volume of
//   its cone frustum (radii of its end nodes): flat ends, no caps, and overlap-inclusive at
//   joints (a child's first frustum overlapping the parent near a branch node counts in both),
//   as QSM cylinder sums are. tube_mesh's enclosed volume adds the caps.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel {

/// One branch's figures. Indices are 0-based into SkeletonStats::branches / skeleton nodes.
struct BranchStats {
  std::int32_t parent = -1;  ///< parent branch, -1 for a stem
  std::uint32_t order = 0;   ///< 0 for a stem, parent's + 1
  std::uint32_t strahler_order = 1;
  std::uint32_t first_node = 0;  ///< node at its start (root end)
  std::uint32_t last_node = 0;
  std::size_t node_count = 0;
  double length = 0.0;               ///< along the polyline
  double chord_length = 0.0;         ///< straight from first to last node
  double tortuosity = 0.0;           ///< length / chord_length; NaN when the chord is 0
  double start_radius = 0.0;         ///< radius of the first node
  double end_radius = 0.0;           ///< radius of the last node
  double mean_radius = 0.0;          ///< length-weighted (the one node's radius for a lone node)
  double angle_to_parent_deg = 0.0;  ///< NaN for a stem
};

/// One branch node's figures: where branches meet (a node with a parent and two or more
/// children, or a root with three or more).
struct BranchNodeStats {
  std::uint32_t node = 0;           ///< skeleton node index
  std::int32_t parent_branch = -1;  ///< the branch coming in; -1 at a root
  std::vector<std::uint32_t> child_branches;
  /// Angle between the outgoing directions of every pair of branches meeting here, in the
  /// order (parent, child 0, child 1, ...) without the parent at a root: pairs (0,1), (0,2),
  /// ..., (1,2), ...
  std::vector<double> pair_angles_deg;
  double parent_radius = 0.0;       ///< local radius of the parent branch here; NaN at a root
  std::vector<double> child_radii;  ///< local radius of each child branch here
  /// parent_radius / child radius, per child (NaN where undefined).
  std::vector<double> radius_ratios;
  /// x with parent_radius^x = sum of child_radius^x (Murray's law: 3); NaN where no positive x
  /// solves it (a child as thick as the parent, a root, a zero radius).
  double murray_exponent = 0.0;
};

struct SkeletonStats {
  double total_length = 0.0;
  std::size_t branch_count = 0;
  std::size_t branch_node_count = 0;  ///< count_branch_nodes
  std::size_t tip_count = 0;          ///< nodes without children (a lone node counts)
  std::uint32_t max_order = 0;
  std::uint32_t max_strahler_order = 0;  ///< 0 for an empty skeleton
  double surface_area = 0.0;             ///< sum of frustum lateral areas (see above)
  double volume = 0.0;                   ///< sum of frustum volumes (see above)
  std::vector<BranchStats> branches;
  std::vector<BranchNodeStats> branch_nodes;
};

/// Every figure above. Never throws; an empty skeleton gives zeros and empty lists.
SkeletonStats compute_stats(const Skeleton& skeleton);

/// The x > 0 with parent^x = sum of children^x, by bisection (relative precision 1e-10); NaN
/// when there is none: fewer than two children, a radius not positive and finite, or a child
/// at least as thick as the parent.
double murray_exponent(double parent_radius, const std::vector<double>& child_radii);

/// The figures as one JSON object (node ids 1-based, as in the skeleton's JSON and SWC; branch
/// ids 0-based, as in --branches, the cylinder table and the VTK files; parent -1 for none;
/// NaN and infinity as null), e.g. {"total_length":..,"branch_count":..,
/// "branches":[{"id":0,"parent":-1,...}],"branch_nodes":[{"node_id":..,...}]}.
std::string stats_json(const SkeletonStats& stats);

}  // namespace geoskel
