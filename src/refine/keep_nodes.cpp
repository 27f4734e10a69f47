// Removes nodes from a skeleton while keeping the tree connected through their ancestors.

#include "geoskel/refine_skeleton.hpp"

namespace geoskel {

std::vector<std::int32_t> keep_nodes(Skeleton& skeleton, const std::vector<bool>& keep) {
  const std::size_t count = skeleton.size();
  // Nearest kept ancestor-or-self, memoized; parents need not come first, so resolve lazily.
  std::vector<std::int32_t> stand_in(count, -2);
  std::vector<std::int32_t> new_index(count, -1);
  std::int32_t next = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (keep[i]) new_index[i] = next++;
  }
  std::vector<std::size_t> path;
  for (std::size_t i = 0; i < count; ++i) {
    std::int64_t at = static_cast<std::int64_t>(i);
    while (at >= 0 && stand_in[static_cast<std::size_t>(at)] == -2 &&
           !keep[static_cast<std::size_t>(at)]) {
      path.push_back(static_cast<std::size_t>(at));
      at = skeleton.nodes[static_cast<std::size_t>(at)].parent;
    }
    std::int32_t resolved = -1;
    if (at >= 0) {
      const auto a = static_cast<std::size_t>(at);
      resolved = keep[a] ? new_index[a] : stand_in[a];
      if (keep[a]) stand_in[a] = new_index[a];
    }
    for (std::size_t p : path) stand_in[p] = resolved;
    path.clear();
  }
  Skeleton kept;
  kept.nodes.reserve(static_cast<std::size_t>(next));
  for (std::size_t i = 0; i < count; ++i) {
    if (!keep[i]) continue;
    SkeletonNode node = skeleton.nodes[i];
    node.parent = node.parent >= 0 ? stand_in[static_cast<std::size_t>(node.parent)] : -1;
    kept.nodes.push_back(node);
  }
  skeleton = std::move(kept);
  return stand_in;
}

std::vector<std::int32_t> compose_node_maps(const std::vector<std::int32_t>& first,
                                            const std::vector<std::int32_t>& second) {
  std::vector<std::int32_t> out(first.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    out[i] = first[i] < 0 ? -1 : second[static_cast<std::size_t>(first[i])];
  }
  return out;
}

}  // namespace geoskel
