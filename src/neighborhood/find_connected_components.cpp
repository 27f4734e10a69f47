// Connected components of the neighborhood graph, numbered by their smallest vertex.

#include "detail/union_find.hpp"
#include "geoskel/neighborhood_graph.hpp"

namespace geoskel {

GraphComponents find_connected_components(const NeighborhoodGraph& graph) {
  const std::size_t count = graph.vertex_count();
  detail::UnionFind sets(count);
  // The graph is symmetric: each edge is in both rows, and joining it once is enough.
  for (std::size_t i = 0; i < count; ++i) {
    for (std::uint32_t e = graph.offsets[i]; e < graph.offsets[i + 1]; ++e) {
      if (graph.targets[e] > i) sets.unite(static_cast<std::uint32_t>(i), graph.targets[e]);
    }
  }
  GraphComponents components;
  std::uint32_t component_count = 0;
  components.label = sets.labels(component_count);
  components.size.assign(component_count, 0);
  for (std::uint32_t label : components.label) ++components.size[label];
  return components;
}

}  // namespace geoskel
