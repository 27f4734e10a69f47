// Paper §4 links every section to one parent, so where two sections of one level grow back
// together the skeleton comes out cut open: two fronts of the geodesic distance meet, and the
// nodes on either side of the meeting face each other, far apart along the tree. Their points
// touch along a whole cross-section of the surface, which is what finds them here.

#include "geoskel/find_loop_edges.hpp"

#include <algorithm>
#include <limits>
#include <queue>

namespace geoskel {
namespace {

using NodePair = std::pair<std::int32_t, std::int32_t>;

/// Graph edges joining the points of two nodes a < b.
struct Contact {
  std::int32_t a = 0;
  std::int32_t b = 0;
  std::uint32_t edges = 0;
};

/// Every pair of nodes whose points are joined by graph edges, with the number of such edges,
/// and in `boundary` the number of edges from each node's points to other nodes' points.
std::vector<Contact> count_contacts(const NeighborhoodGraph& graph,
                                    const std::vector<std::int32_t>& vertex_node,
                                    std::vector<std::uint32_t>& boundary) {
  std::vector<std::uint64_t> keys;
  const std::size_t node_count = boundary.size();
  for (std::size_t u = 0; u < graph.vertex_count(); ++u) {
    const std::int32_t a = vertex_node[u];
    if (a < 0 || static_cast<std::size_t>(a) >= node_count) continue;
    for (std::uint32_t k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k) {
      const std::uint32_t v = graph.targets[k];
      if (v <= u) continue;  // each undirected edge once
      const std::int32_t b = vertex_node[v];
      if (b < 0 || b == a || static_cast<std::size_t>(b) >= node_count) continue;
      ++boundary[static_cast<std::size_t>(a)];
      ++boundary[static_cast<std::size_t>(b)];
      const auto low = static_cast<std::uint64_t>(std::min(a, b));
      const auto high = static_cast<std::uint64_t>(std::max(a, b));
      keys.push_back(low << 32 | high);
    }
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Contact> contacts;
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    contacts.push_back({static_cast<std::int32_t>(keys[i] >> 32),
                        static_cast<std::int32_t>(keys[i] & 0xffffffffu),
                        static_cast<std::uint32_t>(j - i)});
    i = j;
  }
  return contacts;
}

/// The skeleton's edges as an undirected weighted graph, loops added as they are found.
class CurveGraph {
 public:
  explicit CurveGraph(const Skeleton& skeleton) : neighbors_(skeleton.size()) {
    for (std::size_t i = 0; i < skeleton.size(); ++i) {
      const std::int32_t parent = skeleton.nodes[i].parent;
      if (parent >= 0) add(skeleton, static_cast<std::int32_t>(i), parent);
    }
  }

  void add(const Skeleton& skeleton, std::int32_t a, std::int32_t b) {
    const double length = distance(node(skeleton, a).position, node(skeleton, b).position);
    neighbors_[static_cast<std::size_t>(a)].push_back({b, length});
    neighbors_[static_cast<std::size_t>(b)].push_back({a, length});
  }

  /// Whether every way from `from` to `to` along the curves is longer than `limit`: a
  /// Dijkstra search that stops at `limit`, so it visits only the nodes near `from`.
  bool farther_than(std::int32_t from, std::int32_t to, double limit) const {
    std::vector<double> reached(neighbors_.size(), std::numeric_limits<double>::infinity());
    using Entry = std::pair<double, std::int32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    reached[static_cast<std::size_t>(from)] = 0.0;
    queue.push({0.0, from});
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (u == to) return false;
      if (d > reached[static_cast<std::size_t>(u)]) continue;
      for (const Link& link : neighbors_[static_cast<std::size_t>(u)]) {
        const double next = d + link.length;
        if (next > limit || next >= reached[static_cast<std::size_t>(link.node)]) continue;
        reached[static_cast<std::size_t>(link.node)] = next;
        queue.push({next, link.node});
      }
    }
    return true;
  }

 private:
  static const SkeletonNode& node(const Skeleton& skeleton, std::int32_t i) {
    return skeleton.nodes[static_cast<std::size_t>(i)];
  }
  struct Link {
    std::int32_t node;
    double length;
  };
  std::vector<std::vector<Link>> neighbors_;
};

bool is_tree_edge(const Skeleton& skeleton, const Contact& contact) {
  return skeleton.nodes[static_cast<std::size_t>(contact.b)].parent == contact.a ||
         skeleton.nodes[static_cast<std::size_t>(contact.a)].parent == contact.b;
}

double gap(const Skeleton& skeleton, const Contact& contact) {
  return distance(skeleton.nodes[static_cast<std::size_t>(contact.a)].position,
                  skeleton.nodes[static_cast<std::size_t>(contact.b)].position);
}

/// The node pairs that touch along a seam as wide as a cross-section, with radii of one tube
/// and their sections' balls overlapping, closest first.
std::vector<Contact> seams(const Skeleton& skeleton, const std::vector<Contact>& contacts,
                           const std::vector<std::uint32_t>& boundary, const LoopOptions& options) {
  std::vector<Contact> out;
  for (const Contact& contact : contacts) {
    if (is_tree_edge(skeleton, contact)) continue;
    const std::uint32_t smaller = std::min(boundary[static_cast<std::size_t>(contact.a)],
                                           boundary[static_cast<std::size_t>(contact.b)]);
    const double needed = std::max(static_cast<double>(options.min_seam_edges),
                                   options.min_seam_share * static_cast<double>(smaller));
    const double ra = skeleton.nodes[static_cast<std::size_t>(contact.a)].radius;
    const double rb = skeleton.nodes[static_cast<std::size_t>(contact.b)].radius;
    const bool same_tube =
        std::min(ra, rb) > 0.0 && std::max(ra, rb) <= options.max_radius_ratio * std::min(ra, rb);
    if (static_cast<double>(contact.edges) >= needed && same_tube &&
        gap(skeleton, contact) <= options.max_gap_ratio * (ra + rb))
      out.push_back(contact);
  }
  std::sort(out.begin(), out.end(), [&skeleton](const Contact& x, const Contact& y) {
    const double gx = gap(skeleton, x);
    const double gy = gap(skeleton, y);
    if (gx != gy) return gx < gy;
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  return out;
}

}  // namespace

std::vector<NodePair> find_loop_edges(const Skeleton& skeleton, const NeighborhoodGraph& graph,
                                      const std::vector<std::int32_t>& vertex_node,
                                      const LoopOptions& options) {
  std::vector<NodePair> loops;
  if (vertex_node.size() != graph.vertex_count() || skeleton.size() < 2) return loops;
  std::vector<std::uint32_t> boundary(skeleton.size(), 0);
  const std::vector<Contact> contacts = count_contacts(graph, vertex_node, boundary);
  CurveGraph curves(skeleton);
  for (const Contact& seam : seams(skeleton, contacts, boundary, options)) {
    const SkeletonNode& a = skeleton.nodes[static_cast<std::size_t>(seam.a)];
    const SkeletonNode& b = skeleton.nodes[static_cast<std::size_t>(seam.b)];
    // The smaller radius: the section where two fronts meet is a poor ring, often too wide.
    const double limit = options.min_path_ratio *
                         (distance(a.position, b.position) + 2.0 * std::min(a.radius, b.radius));
    if (!curves.farther_than(seam.a, seam.b, limit)) continue;
    curves.add(skeleton, seam.a, seam.b);
    loops.emplace_back(seam.a, seam.b);
  }
  std::sort(loops.begin(), loops.end());
  return loops;
}

}  // namespace geoskel
