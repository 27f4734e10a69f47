#pragma once

#include <cstdint>
#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Removes leaf branches (a chain from a tip up to the nearest branch node) shorter than
/// `spur_length` times the radius of that branch node (or the median radius of the four nodes
/// above it, where smaller: a branch node at a split is a merged ring, wider than the tube it
/// sits on), repeatedly, until none is left. A branch
/// node whose children are all short leaves keeps the longest, so a real fork of short tips
/// is thinned, never erased. Returns, per old node, the index of the node that now stands for
/// it (itself if kept, its nearest kept ancestor if pruned). Relative node order is kept.
std::vector<std::int32_t> prune_spurs(Skeleton& skeleton, double spur_length);

/// Moves every branch node to where its branches meet (paper §6: branch points land one level
/// late). Branch nodes closer to each other than 1.5 times the radius between them are first merged
/// into one; then each is moved to the least-squares meeting point of straight fits of its
/// child branches and of its parent branch beyond the merged zone, and the nodes of merged
/// sections between that point and the split are removed. Returns the old-to-new node map,
/// as prune_spurs does.
std::vector<std::int32_t> place_branch_nodes(Skeleton& skeleton);

/// Removes the nodes of closed end caps: at every tip (and at a root with one child), the run
/// of end nodes whose radius is below `ratio` times the median radius of the next four radii
/// of the branch. Those sections are the shrinking rings of the cap, past the centre of the cap
/// where the medial axis ends. Returns the old-to-new node map, as prune_spurs does.
std::vector<std::int32_t> trim_tip_caps(Skeleton& skeleton, double ratio);

/// Reorders the nodes so that every parent comes before its children (breadth first from the
/// roots, roots and children in their old order). Returns, per old node, its new index.
std::vector<std::int32_t> order_parents_first(Skeleton& skeleton);

/// The node map of two refinements in a row: first[i] then second[...]; -1 stays -1.
std::vector<std::int32_t> compose_node_maps(const std::vector<std::int32_t>& first,
                                            const std::vector<std::int32_t>& second);

/// Keeps the nodes with keep[i] true, in their order; a removed node's children hang from its
/// nearest kept ancestor. Returns, per old node, the new index of itself or of that ancestor
/// (-1 when no ancestor is kept).
std::vector<std::int32_t> keep_nodes(Skeleton& skeleton, const std::vector<bool>& keep);

}  // namespace geoskel
