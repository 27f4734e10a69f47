#pragma once

#include <cstdint>
#include <vector>

#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/params.hpp"

namespace geoskel {

/// Chooses the source point x_s of every connected component (paper §3), in component order.
/// kIndex and kCoordinate fix the source of the component holding that point; every other
/// component uses kAuto: the vertex farthest in the graph from its smallest-index vertex.
/// kExtreme applies to every component. Throws Error(kBadParams) for an index out of range.
std::vector<std::uint32_t> choose_sources(const PointCloud& cloud, const NeighborhoodGraph& graph,
                                          const GraphComponents& components,
                                          const SourceSpec& spec);

}  // namespace geoskel
