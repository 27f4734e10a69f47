// Spur pruning: a short leaf chain hanging from a branch node is noise in the level sets (a
// stray edge, a bump, a section split for one level), not a branch of the shape.

#include <algorithm>

#include "geoskel/refine_skeleton.hpp"

namespace geoskel {
namespace {

struct LeafChain {
  std::vector<std::size_t> nodes;  // tip first, up to the child of the branch node
  double length = 0.0;             // including the edge into the branch node
};

/// Walks up from a tip to the first node with two or more children. Returns false when the
/// walk reaches a root instead: that chain is a whole tree, not a spur.
bool leaf_chain_from(std::size_t tip, const Skeleton& skeleton,
                     const std::vector<std::uint32_t>& children, LeafChain& chain,
                     std::size_t& branch) {
  std::size_t at = tip;
  chain.nodes.assign(1, tip);
  chain.length = 0.0;
  for (;;) {
    const std::int32_t parent = skeleton.nodes[at].parent;
    if (parent < 0) return false;
    const auto p = static_cast<std::size_t>(parent);
    chain.length += distance(skeleton.nodes[at].position, skeleton.nodes[p].position);
    if (children[p] >= 2) {
      branch = p;
      return true;
    }
    at = p;
    chain.nodes.push_back(at);
  }
}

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
  const auto middle = radii.begin() + static_cast<std::ptrdiff_t>(radii.size() / 2);
  std::nth_element(radii.begin(), middle, radii.end());
  return std::min(own, *middle);
}

/// Marks the spurs of one round; returns whether any was found.
bool mark_spurs(const Skeleton& skeleton, double spur_length, std::vector<bool>& keep) {
  const std::vector<std::uint32_t> children = child_counts(skeleton);
  std::vector<std::vector<LeafChain>> short_leaves(skeleton.size());
  LeafChain chain;
  for (std::size_t tip = 0; tip < skeleton.size(); ++tip) {
    std::size_t branch = 0;
    if (children[tip] != 0 || !leaf_chain_from(tip, skeleton, children, chain, branch)) continue;
    if (chain.length < spur_length * reference_radius(skeleton, branch)) {
      short_leaves[branch].push_back(chain);
    }
  }
  bool any = false;
  for (std::size_t b = 0; b < skeleton.size(); ++b) {
    std::vector<LeafChain>& leaves = short_leaves[b];
    if (leaves.empty()) continue;
    if (leaves.size() == children[b]) {
      // Every child is a short leaf: keep the longest (the first on ties) as the tip.
      const auto longest = std::max_element(
          leaves.begin(), leaves.end(),
          [](const LeafChain& a, const LeafChain& c) { return a.length < c.length; });
      leaves.erase(longest);
    }
    for (const LeafChain& leaf : leaves) {
      for (std::size_t node : leaf.nodes) keep[node] = false;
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
