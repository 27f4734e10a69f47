#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/point_cloud.hpp"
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
/// sections between that point and the split are removed. Where the split came early (a child
/// pointing back towards the source is reached from the parent's surface before the junction),
/// the node moves forward instead, onto the junction inside the child that continues the
/// parent, and the parent's sections that bulge towards the early child are removed. Returns
/// the old-to-new node map, as prune_spurs does.
std::vector<std::int32_t> place_branch_nodes(Skeleton& skeleton);

/// Moves every branch node with a parent to the meeting point of its branches' lines again, as
/// place_branch_nodes does, without merging or removing any node: for a skeleton whose chains
/// have moved since (onto the axes of tubes seen from one side, where the barycenters of their
/// sections lie off the axis and so do the lines through them). Only branch nodes with a line
/// fitted through at least one node flagged in `moved` (indexed like the nodes; missing entries
/// are false) move. Then, along each branch leaving a moved branch node, the nodes before the
/// first flagged one, where that lies within 5 of the branch node's radii, move onto the segment
/// between the two (merged rings and crotch scraps that no arc put on an axis). Radii stay.
void reposition_branch_nodes(Skeleton& skeleton, const std::vector<bool>& moved);

/// Removes the nodes of closed end caps: at every tip (and at a root with one child), the run
/// of end nodes whose radius is below `ratio` times the median radius of the next four radii
/// of the branch. Those sections are the shrinking rings of the cap, past the centre of the cap
/// where the medial axis ends. Returns the old-to-new node map, as prune_spurs does.
std::vector<std::int32_t> trim_tip_caps(Skeleton& skeleton, double ratio);

/// Removes the leaf branches that are fronts stopped by a hole in the surface (a missing patch,
/// a side the scanner never saw): the level sets split around the hole and grow back together
/// beyond it, and cut open into a tree one side ends in a short leaf branch whose points touch
/// the surface of nodes farther along the tree than that branch is long. A leaf branch (tip up
/// to its branch node) is removed when it is at most 8 radii r of its branch node long and at
/// least 1 % (and 8) of the graph edges from the points of its tip half reach nodes that lie
/// between its length + 2 r and twice that along the tree and that go on for 2 r or more
/// beyond (where the other side ends too, two fronts of a loop met head on, and that stays).
/// Only where the graph resolves the tube (mean edge at most r / 4): in a sparse scan edges
/// jump between neighbouring twigs. `vertex_node` is the node of every graph vertex (-1 for
/// none), as PointLabels::node in the graph's order. Returns the old-to-new node map, as
/// prune_spurs does.
std::vector<std::int32_t> drop_hole_tips(Skeleton& skeleton, const NeighborhoodGraph& graph,
                                         std::span<const std::int32_t> vertex_node);

/// Merges the arcs of rings cut by a hole: where holes cut a tube's ring into arcs over a few
/// levels, each arc becomes a section, and the tree a branch node with a short leaf per arc.
/// A leaf branch at most 8 radii long is an arc when at least three fifths of its sections,
/// each joined with the other points of its level and component around it (within 2.2 radii,
/// at least half as many as its own), fit one circle (fit_section_circle) whose radius is
/// within 35 % of the tube's (the median radius of the branch above the split) and whose
/// centre is within 1.2 radii of the section: the sections of a real fork at one level are
/// separate rings. The leaf's nodes are removed; where the largest share of the other points
/// belongs to a node of the same level, that node moves to the circle's centre and takes its
/// radius. Repeated while arcs are found (a ring cut in three: at most 4 rounds). Only where
/// the points resolve the tube: the mean of their vertex_spacing over the leaf's points at
/// most a quarter of the tube's radius. `graph` is the cloud's neighborhood graph;
/// `vertex_node` and `vertex_level` are each point's node and level (PointLabels, -1 for none).
/// Returns the old-to-new node map; an arc's node maps to the node it joined, or to its nearest
/// kept ancestor.
std::vector<std::int32_t> merge_hole_arcs(Skeleton& skeleton, const PointCloud& cloud,
                                          const NeighborhoodGraph& graph,
                                          std::span<const std::int32_t> vertex_node,
                                          std::span<const std::int32_t> vertex_level);

/// Extends every closed tip (a leaf, or a root with one child) to where its medial axis ends:
/// the last nodes kept stop short of it (trim_tip_caps drops a cap's shrinking rings, and a
/// sparse tip's last levels are crossed in a few jagged sections). Along the line from the
/// node three radii r inward to the tip, the tip's points within 1.5 r of that line reach to a
/// far end (their 99th percentile along it). Where the points at that end lie near the line,
/// it is a cap's pole, and a node with the run's median radius goes one radius before it, when
/// that is more than 0.1 r and at most 3 r beyond the tip. Open ends (a cut stem, a vessel's
/// inlet: the points at the far end form a rim) and tips with fewer than 24 points in the tube
/// stay. `vertex_node` is each cloud point's node (-1 for none), as PointLabels::node in the
/// cloud's order. Returns the old-to-new node map (new nodes come after the old ones in the old
/// numbering; parents stay first).
std::vector<std::int32_t> extend_tips(Skeleton& skeleton, const PointCloud& cloud,
                                      std::span<const std::int32_t> vertex_node);

/// Moves each node inside a chain (one parent, one child, at least 1.5 of its radii from the
/// chain's ends) to the centre of its tube's cross-section: the circle through the cloud points
/// within 0.15 r of the plane across the chain's direction at the node (the principal direction
/// of the chain's nodes within 2 r), among the points of the chain's nodes within 4 r along it
/// (and of the node that ends the chain there) and within 2.5 r of the node. Only where that
/// circle is a clean arc: at least 24 points, their median deviation at most 12 % of its
/// radius, its radius 0.3-3 times the node's and within 10 % of the median of the circles along
/// the chain within 2 r (at least three), and its centre at most 1.2 r away (the radius stays).
/// A level set cuts its tube obliquely around bends and on tubes seen from
/// one side; the slab across the chain does not. Every node is fitted from the positions
/// before any moved. `vertex_node` is each cloud point's node (-1 for none), as
/// PointLabels::node in the cloud's order. Returns which nodes moved.
std::vector<bool> center_on_cross_sections(Skeleton& skeleton, const PointCloud& cloud,
                                           std::span<const std::int32_t> vertex_node);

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
