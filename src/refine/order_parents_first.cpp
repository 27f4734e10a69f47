// Breadth-first renumbering so that parents precede children, as SWC readers expect.

#include "geoskel/refine_skeleton.hpp"

namespace geoskel {

std::vector<std::int32_t> order_parents_first(Skeleton& skeleton) {
  const std::size_t count = skeleton.size();
  std::vector<std::uint32_t> child_start(count + 1, 0);
  for (const SkeletonNode& node : skeleton.nodes) {
    if (node.parent >= 0) ++child_start[static_cast<std::size_t>(node.parent) + 1];
  }
  for (std::size_t i = 0; i < count; ++i) child_start[i + 1] += child_start[i];
  std::vector<std::uint32_t> child_list(child_start[count]);
  std::vector<std::uint32_t> fill(child_start.begin(), child_start.end() - 1);
  for (std::size_t i = 0; i < count; ++i) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    if (parent >= 0)
      child_list[fill[static_cast<std::size_t>(parent)]++] = static_cast<std::uint32_t>(i);
  }
  std::vector<std::uint32_t> order;
  order.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (skeleton.nodes[i].parent >= 0) continue;
    const std::size_t tree_start = order.size();
    order.push_back(static_cast<std::uint32_t>(i));
    for (std::size_t at = tree_start; at < order.size(); ++at) {
      const std::uint32_t u = order[at];
      order.insert(order.end(), child_list.begin() + child_start[u],
                   child_list.begin() + child_start[u + 1]);
    }
  }
  std::vector<std::int32_t> new_index(count, -1);
  for (std::size_t k = 0; k < order.size(); ++k) new_index[order[k]] = static_cast<std::int32_t>(k);
  Skeleton ordered;
  ordered.nodes.reserve(order.size());
  for (std::uint32_t old : order) {
    SkeletonNode node = skeleton.nodes[old];
    if (node.parent >= 0) node.parent = new_index[static_cast<std::size_t>(node.parent)];
    ordered.nodes.push_back(node);
  }
  skeleton = std::move(ordered);
  return new_index;
}

}  // namespace geoskel
