// Tips that are fronts stopped by a hole. Where the surface has a hole (a missing patch, a side
// the scanner never saw), the level sets split around it and grow back together beyond it:
// cut open into a tree, one of the two sides becomes a short leaf branch whose last sections
// sit against the other side. A real tip stands free: the graph edges of its points reach only
// its own branch and the junction it grows from. A hole's tip touches the surface of nodes
// farther along the tree than its own branch is long, which is what finds it here.

#include <algorithm>
#include <queue>
#include <utility>

#include "detail/grouped_indices.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_children.hpp"
#include "refine/skeleton_runs.hpp"

namespace geoskel {
namespace {

// A leaf branch longer than this many radii of its branch node is a branch, whatever it
// touches (the fronts of the quality suite's holes were 3 to 5 radii long).
constexpr double kMaxTipLength = 8.0;
// Nodes within the tip's length plus this many radii of the branch node, along the tree, are
// its own surroundings: the junction's other branches start there. The other side of a hole
// must also go on at least this far past the contact.
constexpr double kOwnReach = 2.0;
// The share of the leaf branch, from its tip, whose points are looked at: a hole's front
// touches the other side at its end, the twigs of a fork touch near their base.
constexpr double kEndShare = 0.5;
// The tip touches the far surface with at least this many graph edges and this share of the
// edges of its points (fronts of the suite's holes: 3 to 12 %; real tips: 0, and 0.3 % at the
// end of a trunk whose cap folds back on its last sections).
constexpr std::uint32_t kMinContactEdges = 8;
constexpr double kMinContactShare = 0.01;
// The tip's mean graph edge is at most this share of the branch node's radius. In sparser
// clouds edges jump between neighbouring twigs: without this test the TreePointCloud scans
// lost 3 of their 22 found tips and 1.3 points of coverage on average.
constexpr double kMaxEdgeToRadius = 0.25;

/// Per node, the length of the longest path down from it to a tip (parents come first, so
/// one backward sweep sees every child before its parent).
std::vector<double> heights(const Skeleton& skeleton) {
  std::vector<double> height(skeleton.size(), 0.0);
  for (std::size_t i = skeleton.size(); i-- > 0;) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    if (parent < 0 || static_cast<std::size_t>(parent) >= i) continue;
    const auto up = static_cast<std::size_t>(parent);
    height[up] = std::max(
        height[up], height[i] + distance(skeleton.nodes[i].position, skeleton.nodes[up].position));
  }
  return height;
}

/// Distances along the tree from `from` to the nodes within `reach` of it (stamp = from; the
/// others keep an older stamp), by a Dijkstra over parent and child edges that stops there.
void distances_within(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                      std::size_t from, double reach, std::vector<std::int64_t>& stamp,
                      std::vector<double>& tree_distance) {
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  queue.emplace(0.0, from);
  const auto mark = static_cast<std::int64_t>(from);
  while (!queue.empty()) {
    // Not a structured binding: the lambda below captures them, which clang 14 refuses.
    const double d = queue.top().first;
    const std::size_t u = queue.top().second;
    queue.pop();
    if (stamp[u] == mark) continue;
    stamp[u] = mark;
    tree_distance[u] = d;
    auto visit = [&](std::size_t v) {
      const double next = d + distance(skeleton.nodes[u].position, skeleton.nodes[v].position);
      if (stamp[v] != mark && next <= reach) queue.emplace(next, v);
    };
    if (skeleton.nodes[u].parent >= 0) visit(static_cast<std::size_t>(skeleton.nodes[u].parent));
    for (std::uint32_t child : kids.of(u)) visit(child);
  }
}

}  // namespace

std::vector<std::int32_t> drop_hole_tips(Skeleton& skeleton, const NeighborhoodGraph& graph,
                                         std::span<const std::int32_t> vertex_node) {
  const std::size_t count = skeleton.size();
  std::vector<bool> keep(count, true);
  if (vertex_node.size() != graph.vertex_count()) return keep_nodes(skeleton, keep);
  const detail::SkeletonChildren kids(skeleton);
  const detail::GroupedIndices members(vertex_node, count);
  const std::vector<double> height = heights(skeleton);
  std::vector<std::int64_t> stamp(count, -1);
  std::vector<double> tree_distance(count, 0.0);
  for (std::size_t tip = 0; tip < count; ++tip) {
    if (kids.count(tip) != 0 || skeleton.nodes[tip].parent < 0) continue;
    const detail::LeafBranch leaf = detail::leaf_branch(skeleton, kids, tip);
    if (leaf.chain.empty()) continue;
    const double radius = skeleton.nodes[leaf.branch_node].radius;
    if (!(radius > 0.0) || leaf.length > kMaxTipLength * radius) continue;
    // The other side of a hole runs beside the tip from the branch node on: its nodes are
    // about twice the tip's length away along the tree. Twigs of other branches that a sparse
    // crown's graph links to the tip are much farther, and do not count.
    const double own = leaf.length + kOwnReach * radius;
    distances_within(skeleton, kids, tip, 2.0 * own, stamp, tree_distance);
    std::uint32_t edges = 0;
    std::uint32_t far = 0;
    double edge_length = 0.0;
    // Only the tip's end counts: there a hole's front lies against the other side, while the
    // twigs of a fork (which a sparse scan's graph links near their base) end apart.
    for (std::size_t node : leaf.chain) {
      if (tree_distance[node] > kEndShare * leaf.length) break;
      for (const std::uint32_t u : members.of(node)) {
        for (std::uint32_t e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
          ++edges;
          edge_length += graph.lengths[e];
          const std::int32_t other = vertex_node[graph.targets[e]];
          if (other < 0 || static_cast<std::size_t>(other) >= count) continue;
          const auto o = static_cast<std::size_t>(other);
          // The other side of a hole goes on past the tip's end; where it ends there too, two
          // fronts met head on, as on a loop cut open (a torus), and that stays.
          if (stamp[o] == static_cast<std::int64_t>(tip) && tree_distance[o] > own &&
              height[o] >= kOwnReach * radius)
            ++far;
        }
      }
    }
    // Where the graph's edges are not much shorter than the tube is wide (a sparse scan's
    // twigs), edges jump between neighbouring twigs, and a touch says nothing.
    const bool resolved = edges > 0 && edge_length / edges <= kMaxEdgeToRadius * radius;
    if (resolved && far >= kMinContactEdges && far >= kMinContactShare * edges) {
      for (std::size_t node : leaf.chain) keep[node] = false;
    }
  }
  return keep_nodes(skeleton, keep);
}

}  // namespace geoskel
