#pragma once

// Runs of a skeleton between branch nodes, walked from a branch node down one child or up to
// the previous branch node, or from a tip up to its branch node, and their median radius: what
// branch placement, spur pruning and the hole-tip test measure a branch by.

#include <cstddef>
#include <limits>
#include <vector>

#include "geoskel/skeleton.hpp"
#include "refine/skeleton_children.hpp"

namespace geoskel::detail {

/// Nodes below `branch` along its child `first`, up to `max_length` of curve or to the next
/// branch node or tip (included).
std::vector<std::size_t> child_run(const Skeleton& skeleton, const SkeletonChildren& kids,
                                   std::size_t branch, std::size_t first,
                                   double max_length = std::numeric_limits<double>::infinity());

/// Ancestors of `branch` up to the previous branch node or root (included; `branch` is not),
/// nearest first, with their curve distance from it.
void parent_run(const Skeleton& skeleton, const SkeletonChildren& kids, std::size_t branch,
                std::vector<std::size_t>& nodes, std::vector<double>& arc);

/// A leaf branch: the nodes from a tip up to the first node with two or more children (not
/// included), that branch node, and the curve length from the tip to it.
struct LeafBranch {
  std::vector<std::size_t> chain;  ///< tip first
  std::size_t branch_node = 0;
  double length = 0.0;
};

/// The leaf branch that ends at `tip`; its chain is empty when the walk up reaches a root
/// first (a component that is one chain has no leaf branch: it is a whole tree, not a spur).
LeafBranch leaf_branch(const Skeleton& skeleton, const SkeletonChildren& kids, std::size_t tip);

/// Whether `node`, with `child_count` children, ends a curve: a leaf below its parent, or a
/// root with one child (degree 1 in the undirected tree; a lone node is not).
inline bool is_curve_end(const Skeleton& skeleton, std::size_t node, std::size_t child_count) {
  return child_count + (skeleton.nodes[node].parent >= 0 ? 1 : 0) == 1;
}

/// The nodes of the end run starting at `tip` (a leaf, or a root with one child) and moving
/// along the curve (up through parents from a leaf, down through the only child from a root)
/// until a branch node or `max_length` of curve; `tip` first.
std::vector<std::size_t> end_run(const Skeleton& skeleton, const SkeletonChildren& kids,
                                 std::size_t tip, double max_length);

/// The upper median of the nodes' radii; `nodes` must not be empty.
double median_radius(const Skeleton& skeleton, const std::vector<std::size_t>& nodes);

}  // namespace geoskel::detail
