#pragma once

// Hand-made neighborhood graphs for the tests of the stages that read one.

#include <cstdint>
#include <vector>

#include "geoskel/neighborhood_graph.hpp"

namespace geoskel::test {

struct WeightedEdge {
  std::uint32_t a;
  std::uint32_t b;
  float length;
};

/// A symmetric CSR graph with sorted rows from an undirected edge list.
NeighborhoodGraph graph_from_edges(std::size_t vertex_count,
                                   const std::vector<WeightedEdge>& edges);

}  // namespace geoskel::test
