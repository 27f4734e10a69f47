#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "geoskel/neighborhood_graph.hpp"

namespace geoskel {

inline constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

/// The distance map and geodesic graph G(X, n, x_s) of paper §3: the length of the shortest
/// path in the neighborhood graph from every vertex to its source, and the next vertex on
/// that path. The predecessors form a tree rooted at each source.
struct GeodesicField {
  std::vector<double> distance;            ///< +infinity where no source is reachable
  std::vector<std::uint32_t> predecessor;  ///< kNoVertex at a source and where unreachable
  std::vector<std::uint32_t> sources;
  /// The farthest vertex of each source's tree (ties to the smallest index), per source.
  std::vector<std::uint32_t> farthest;
};

/// Dijkstra from several sources at once, each its own tree (give one source per connected
/// component). Ties are broken by vertex index, so the trees are deterministic.
GeodesicField compute_geodesic_field(const NeighborhoodGraph& graph,
                                     const std::vector<std::uint32_t>& sources);

}  // namespace geoskel
