#pragma once

// The edges that join the parts of a neighborhood graph which a larger n would join, without
// raising n everywhere. A scan with gaps (a tree seen through its own leaves, a vessel with a
// stretch missing) falls apart at the floor n; the order that would connect it reaches across
// neighbouring twigs all over the cloud, and every such edge is a geodesic short-cut.

#include <vector>

#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/point_cloud.hpp"
#include "neighborhood/bridge_edges.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel::detail {

/// The shortest edges of `lists` that join the components: each point's nearest neighbour in
/// another component is a candidate, and the candidates are taken shortest first where they
/// join two components not joined yet (Kruskal over the components). That is a spanning forest
/// of the components, so no two points of one component get a shorter path through it. Two
/// components that no list reaches across stay apart. Sorted pairs (i < j), the same whatever
/// the thread count.
std::vector<Edge> join_components(const PointCloud& cloud, const NearestNeighborLists& lists,
                                  const GraphComponents& components);

}  // namespace geoskel::detail
