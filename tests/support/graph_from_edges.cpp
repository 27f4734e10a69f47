#include "support/graph_from_edges.hpp"

#include <algorithm>
#include <utility>

namespace geoskel::test {

NeighborhoodGraph graph_from_edges(std::size_t vertex_count,
                                   const std::vector<WeightedEdge>& edges) {
  std::vector<std::vector<std::pair<std::uint32_t, float>>> rows(vertex_count);
  for (const WeightedEdge& e : edges) {
    rows[e.a].emplace_back(e.b, e.length);
    rows[e.b].emplace_back(e.a, e.length);
  }
  NeighborhoodGraph g;
  g.offsets.push_back(0);
  for (auto& row : rows) {
    std::sort(row.begin(), row.end());
    for (const auto& [target, length] : row) {
      g.targets.push_back(target);
      g.lengths.push_back(length);
    }
    g.offsets.push_back(static_cast<std::uint32_t>(g.targets.size()));
  }
  return g;
}

}  // namespace geoskel::test
