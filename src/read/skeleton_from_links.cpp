// Orders skeleton nodes parents-first from parent links or from undirected edges (BFS).
#include "read/skeleton_from_links.hpp"

#include <functional>
#include <limits>
#include <queue>

#include "geoskel/error.hpp"

namespace geoskel::detail {
namespace {

// Compressed adjacency: the neighbours of u are targets[offsets[u] .. offsets[u + 1]).
struct Adjacency {
  std::vector<std::size_t> offsets;
  std::vector<std::size_t> targets;
};

Adjacency make_adjacency(std::size_t count,
                         const std::vector<std::pair<std::size_t, std::size_t>>& links) {
  Adjacency adjacency;
  adjacency.offsets.assign(count + 1, 0);
  for (const auto& [from, to] : links) ++adjacency.offsets[from + 1];
  for (std::size_t u = 0; u < count; ++u) adjacency.offsets[u + 1] += adjacency.offsets[u];
  adjacency.targets.resize(links.size());
  std::vector<std::size_t> fill(adjacency.offsets.begin(), adjacency.offsets.end() - 1);
  for (const auto& [from, to] : links) adjacency.targets[fill[from]++] = to;
  return adjacency;
}

void check_size(std::size_t count, const std::string& path) {
  if (count > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error(ErrorKind::kLimit, "too many skeleton nodes: " + std::to_string(count), path);
}

}  // namespace

Skeleton order_parents_first(std::vector<SkeletonNode> nodes,
                             const std::vector<std::int64_t>& parents,
                             const std::vector<std::int64_t>& ids, const std::string& path) {
  const std::size_t count = nodes.size();
  check_size(count, path);
  std::vector<std::pair<std::size_t, std::size_t>> child_links;
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
  for (std::size_t i = 0; i < count; ++i) {
    if (parents[i] < 0)
      ready.push(i);
    else
      child_links.emplace_back(static_cast<std::size_t>(parents[i]), i);
  }
  const Adjacency children = make_adjacency(count, child_links);

  // Kahn's topological sort with a min-heap: the identity whenever the file is already
  // parent-first, and deterministic otherwise.
  constexpr std::int32_t kUnplaced = -1;
  std::vector<std::int32_t> new_index(count, kUnplaced);
  Skeleton skeleton;
  skeleton.nodes.reserve(count);
  std::uint32_t tree_count = 0;
  while (!ready.empty()) {
    const std::size_t u = ready.top();
    ready.pop();
    SkeletonNode node = nodes[u];
    if (parents[u] < 0) {
      node.parent = -1;
      node.component = tree_count++;
    } else {
      node.parent = new_index[static_cast<std::size_t>(parents[u])];
      node.component = skeleton.nodes[static_cast<std::size_t>(node.parent)].component;
    }
    new_index[u] = static_cast<std::int32_t>(skeleton.nodes.size());
    skeleton.nodes.push_back(node);
    for (std::size_t k = children.offsets[u]; k < children.offsets[u + 1]; ++k)
      ready.push(children.targets[k]);
  }
  if (skeleton.nodes.size() < count) {
    std::size_t stuck = 0;
    while (new_index[stuck] != kUnplaced) ++stuck;
    const std::int64_t name = stuck < ids.size() ? ids[stuck] : static_cast<std::int64_t>(stuck);
    throw Error(ErrorKind::kFormat,
                "parent links form a cycle through node " + std::to_string(name), path);
  }
  return skeleton;
}

Skeleton skeleton_from_edges(std::vector<SkeletonNode> nodes,
                             const std::vector<std::pair<std::size_t, std::size_t>>& edges,
                             const std::string& path) {
  const std::size_t count = nodes.size();
  check_size(count, path);
  std::vector<std::pair<std::size_t, std::size_t>> links;
  links.reserve(2 * edges.size());
  for (const auto& [a, b] : edges) {
    if (a == b) continue;  // a polyline repeating a vertex, or two merged duplicates
    links.emplace_back(a, b);
    links.emplace_back(b, a);
  }
  const Adjacency adjacency = make_adjacency(count, links);

  // Breadth-first search from the lowest unvisited index; the first edge to reach a node makes
  // its parent link, later ones (repeats, cycles) are dropped.
  std::vector<std::int64_t> parents(count, -1);
  std::vector<bool> visited(count, false);
  std::queue<std::size_t> queue;
  for (std::size_t root = 0; root < count; ++root) {
    if (visited[root]) continue;
    visited[root] = true;
    queue.push(root);
    while (!queue.empty()) {
      const std::size_t u = queue.front();
      queue.pop();
      for (std::size_t k = adjacency.offsets[u]; k < adjacency.offsets[u + 1]; ++k) {
        const std::size_t v = adjacency.targets[k];
        if (visited[v]) continue;
        visited[v] = true;
        parents[v] = static_cast<std::int64_t>(u);
        queue.push(v);
      }
    }
  }
  return order_parents_first(std::move(nodes), parents, {}, path);
}

}  // namespace geoskel::detail
