// Counts on the parent links of a skeleton.

#include "geoskel/skeleton.hpp"

namespace geoskel {

std::vector<std::uint32_t> child_counts(const Skeleton& skeleton) {
  std::vector<std::uint32_t> children(skeleton.size(), 0);
  for (const SkeletonNode& node : skeleton.nodes) {
    if (node.parent >= 0) ++children[static_cast<std::size_t>(node.parent)];
  }
  return children;
}

std::size_t count_branch_nodes(const Skeleton& skeleton) {
  // A branch node has three or more incident curve pieces: two children and a parent, or three
  // children at a root.
  const std::vector<std::uint32_t> children = child_counts(skeleton);
  std::size_t count = 0;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::uint32_t degree = children[i] + (skeleton.nodes[i].parent >= 0 ? 1u : 0u);
    if (degree >= 3) ++count;
  }
  return count;
}

std::size_t count_endpoints(const Skeleton& skeleton) {
  const std::vector<std::uint32_t> children = child_counts(skeleton);
  std::size_t count = 0;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::uint32_t degree = children[i] + (skeleton.nodes[i].parent >= 0 ? 1u : 0u);
    if (degree <= 1) ++count;
  }
  return count;
}

std::size_t count_roots(const Skeleton& skeleton) {
  std::size_t count = 0;
  for (const SkeletonNode& node : skeleton.nodes) count += node.parent < 0 ? 1 : 0;
  return count;
}

std::size_t count_loops(const Skeleton& skeleton) { return skeleton.loop_edges.size(); }

}  // namespace geoskel
