// Turning the links a skeleton file gives (parent pointers, or undirected edges) into a
// Skeleton whose parents come before their children, as the Skeleton invariant requires.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

/// Reorders `nodes` (in file order; their `parent` fields are ignored) so that every parent
/// comes first, given `parents[i]`, the file index of node i's parent or -1. Among the nodes
/// whose parent is placed, the one earliest in the file goes next, so a file already in
/// parent-first order keeps its order exactly. Sets `component` to the index of each node's
/// tree. Throws Error(kFormat) when the links form a cycle, naming the node by `ids[i]` (its id
/// in the file) where given, and Error(kLimit) above 2^31 - 1 nodes.
Skeleton order_parents_first(std::vector<SkeletonNode> nodes,
                             const std::vector<std::int64_t>& parents,
                             const std::vector<std::int64_t>& ids, const std::string& path);

/// Builds the skeleton from undirected edges between file indices: each connected piece
/// becomes one tree, rooted at its lowest index, parents found by breadth-first search. Self
/// loops, repeated edges and edges that would close a cycle are dropped.
Skeleton skeleton_from_edges(std::vector<SkeletonNode> nodes,
                             const std::vector<std::pair<std::size_t, std::size_t>>& edges,
                             const std::string& path);

}  // namespace geoskel::detail
