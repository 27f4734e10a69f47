// Spur pruning: a short leaf chain hanging from a branch node is noise in the level sets (a
// stray edge, a bump, a section split for one level), not a branch of the shape.

#include <algorithm>
#include <utility>

#include "detail/median.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_children.hpp"
#include "refine/skeleton_runs.hpp"

namespace geoskel {
namespace {

/// The radius a spur is measured against: the branch node's, or the median of the next few
/// nodes above it where that is smaller. A branch node found where a level set splits stands
/// for a merged ring around the junction, up to twice the tube's radius; against that, a real
/// branch leaving one level late looked like a spur (the Y's other arm, from one arm's tip).
double reference_radius(const Skeleton& skeleton, std::size_t branch) {
  constexpr int kParentNodes = 4;
  std::vector<double> radii;
  std::int32_t at = skeleton.nodes[branch].parent;
  for (int i = 0; i < kParentNodes && at >= 0; ++i) {
    radii.push_back(skeleton.nodes[static_cast<std::size_t>(at)].radius);
    at = skeleton.nodes[static_cast<std::size_t>(at)].parent;
  }
  const double own = skeleton.nodes[branch].radius;
  if (radii.empty()) return own;
  return std::min(own, detail::upper_median_in_place(radii));
}

/// The median radius of the nodes above `branch`, up to the previous branch node or root.
double parent_run_radius(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                         std::size_t branch) {
  std::vector<std::size_t> nodes;
  std::vector<double> arc;
  detail::parent_run(skeleton, kids, branch, nodes, arc);
  return nodes.empty() ? skeleton.nodes[branch].radius : detail::median_radius(skeleton, nodes);
}

/// reference_radius, capped by the tubes around the junction: a front that came in through a
/// thin branch reaches a thick tube as a ring that grows around it, and inflates the branch
/// node and many nodes above it far beyond either tube. The leaf then sits on a tube at most
/// as thick as its thickest sibling or its parent branch as a whole. Measured on the quality
/// suite: the trunk+twig shape seen from the twig's tip lost half its trunk as a spur without
/// this, and branch-node counts of the depth-5 trees under uneven density became exact.
double leaf_reference_radius(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                             std::size_t branch, std::size_t leaf_first) {
  const double reference = reference_radius(skeleton, branch);
  double sibling = 0.0;
  for (const std::uint32_t other : kids.of(branch)) {
    if (other != leaf_first)
      sibling = std::max(sibling, detail::median_radius(
                                      skeleton, detail::child_run(skeleton, kids, branch, other)));
  }
  if (sibling <= 0.0) return reference;
  return std::min(reference, std::max(sibling, parent_run_radius(skeleton, kids, branch)));
}

/// Marks the spurs of one round; returns whether any was found.
bool mark_spurs(const Skeleton& skeleton, double spur_length, std::vector<bool>& keep) {
  const detail::SkeletonChildren kids(skeleton);
  std::vector<std::vector<detail::LeafBranch>> short_leaves(skeleton.size());
  for (std::size_t tip = 0; tip < skeleton.size(); ++tip) {
    if (kids.count(tip) != 0) continue;
    detail::LeafBranch leaf = detail::leaf_branch(skeleton, kids, tip);
    if (leaf.chain.empty()) continue;
    const std::size_t branch = leaf.branch_node;
    const double reference = leaf_reference_radius(skeleton, kids, branch, leaf.chain.back());
    if (leaf.length < spur_length * reference) short_leaves[branch].push_back(std::move(leaf));
  }
  bool any = false;
  for (std::size_t b = 0; b < skeleton.size(); ++b) {
    std::vector<detail::LeafBranch>& leaves = short_leaves[b];
    if (leaves.empty()) continue;
    if (leaves.size() == kids.count(b)) {
      // Every child is a short leaf: keep the longest (the first on ties) as the tip.
      const auto longest =
          std::max_element(leaves.begin(), leaves.end(),
                           [](const detail::LeafBranch& a, const detail::LeafBranch& c) {
                             return a.length < c.length;
                           });
      leaves.erase(longest);
    }
    for (const detail::LeafBranch& leaf : leaves) {
      for (std::size_t node : leaf.chain) keep[node] = false;
      any = true;
    }
  }
  return any;
}

}  // namespace

std::vector<std::int32_t> prune_spurs(Skeleton& skeleton, double spur_length) {
  std::vector<std::int32_t> remap(skeleton.size());
  for (std::size_t i = 0; i < remap.size(); ++i) remap[i] = static_cast<std::int32_t>(i);
  if (spur_length <= 0.0) return remap;
  for (;;) {
    std::vector<bool> keep(skeleton.size(), true);
    if (!mark_spurs(skeleton, spur_length, keep)) return remap;
    remap = compose_node_maps(remap, keep_nodes(skeleton, keep));
  }
}

}  // namespace geoskel
