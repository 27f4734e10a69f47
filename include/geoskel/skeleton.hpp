#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "geoskel/vec3.hpp"

namespace geoskel {

/// One node of a skeletal curve: the centroid of one section of one level set.
struct SkeletonNode {
  Vec3 position;
  double radius = 0.0;       ///< cross-section radius (robust spread of the section), cloud units
  std::int32_t parent = -1;  ///< index of the parent node, -1 at a root
  std::int32_t level = -1;   ///< level index i within its component (d_i), -1 if none
  std::uint32_t component = 0;  ///< connected component of the neighborhood graph it came from
};

/// A forest of skeletal curves: one tree per connected component of the input.
/// Invariant: a node's parent has a smaller index than the node, so parents come first.
struct Skeleton {
  std::vector<SkeletonNode> nodes;
  /// Extra, non-tree edges between two node indices (smaller first, sorted), each closing one
  /// independent cycle of the graph: where two sections of one level merge again (a torus, a
  /// handle, vessels that rejoin). Empty unless Params::keep_loops; the parent links alone
  /// stay a forest, and every tree algorithm (branches, refine, tubes) ignores these.
  std::vector<std::pair<std::int32_t, std::int32_t>> loop_edges;

  std::size_t size() const { return nodes.size(); }
  bool empty() const { return nodes.empty(); }
};

/// Number of children of every node.
std::vector<std::uint32_t> child_counts(const Skeleton& skeleton);

/// Nodes where three or more curve pieces meet: a parent and two children, or three children
/// at a root (a root with two children is the middle of one curve).
std::size_t count_branch_nodes(const Skeleton& skeleton);

/// Nodes with no children (the tips), plus every root with exactly one child (the other end
/// of its curve). A lone node counts as one endpoint.
std::size_t count_endpoints(const Skeleton& skeleton);

/// Nodes whose parent is -1.
std::size_t count_roots(const Skeleton& skeleton);

/// Independent cycles of the graph (parent links plus loop edges): the number of loop edges.
std::size_t count_loops(const Skeleton& skeleton);

}  // namespace geoskel
