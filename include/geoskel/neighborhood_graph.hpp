#pragma once

#include <cstdint>
#include <vector>

#include "geoskel/default_init_allocator.hpp"
#include "geoskel/point_cloud.hpp"

namespace geoskel {

/// The neighborhood graph N(X, n) of paper §3: vertex i is input point i, and (i, j) is an
/// edge when j is among the n nearest points of i or i among the n nearest of j. Stored
/// symmetric in compressed sparse rows: the neighbours of i are
/// targets[offsets[i] .. offsets[i + 1]), sorted by index, each with its Euclidean length.
struct NeighborhoodGraph {
  int neighbor_count = 0;              ///< n as used
  std::vector<std::uint32_t> offsets;  ///< size vertex_count() + 1
  /// Size 2 * edge count. Not zero-filled on resize: the builder's threads write every entry,
  /// so its pages are first touched in parallel.
  DefaultInitVector<std::uint32_t> targets;
  DefaultInitVector<float> lengths;  ///< parallel to targets, cloud units
  /// Per vertex, how far apart its contour and the next lie (see bridge_contours in
  /// build_neighborhood_graph): the length of its longest bridge, or half of its longest
  /// bridge between the planes of a planar scan; 0 where it has none. Its mean edge length
  /// (mostly along its own contour) underestimates that spacing. Empty when no vertex has a
  /// bridge.
  std::vector<float> contour_gap;
  /// The number of parallel planes the cloud lies on when it was recognised as a planar scan
  /// (see bridge_contours in build_neighborhood_graph); 0 otherwise.
  std::size_t plane_count = 0;
  /// With the automatic n: the edges added to join the parts its graph left apart (gaps in
  /// the scan; see build_neighborhood_graph); 0 when it was connected or n was given.
  std::size_t join_count = 0;

  std::size_t vertex_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t edge_count() const { return targets.size() / 2; }
};

/// Builds N(X, n). With neighbor_count == 0, n is min_neighbor_count (clamped to size - 1), and
/// the parts that graph leaves apart are joined where the max_neighbor_count nearest of their
/// points reach across: by the shortest such edges, one per join (a spanning tree of the
/// parts), so no geodesic inside a part gets shorter. A larger n everywhere would join them
/// too, but with edges across neighbouring twigs all over the cloud. Uses one octree of the points'
/// Morton order, queried a leaf at a time in parallel; the result does not depend on the
/// thread count. Throws Error(kBadGeometry) with fewer
/// than neighbor_count + 1 points.
///
/// With max_edge_ratio > 0, an edge longer than max_edge_ratio times the n-th neighbour distance
/// of either endpoint is left out: the link from a stray point to a dense surface (the stray
/// point's neighbours are far, the surface point's are near), the short-cut that would carry a
/// geodesic across the shape. 0 keeps the paper's graph.
///
/// With bridge_contours, a cloud that is a stack of parallel planes (a planar scan: CT or MRI
/// contours) gets an edge from every point to its nearest point on each neighbouring plane,
/// and across its own plane where its contour is the last on one side (find_slice_stack,
/// find_slice_bridges). In any other cloud, a point whose min_neighbor_count nearest neighbours
/// (or neighbor_count, when given) all lie within 20 degrees of one line gets an edge to the
/// nearest point across that line on each side, among its 48 nearest: on a planar scan (CT
/// contours) or along LiDAR scan lines the nearest points are all on the point's own contour,
/// and without these edges the graph links contours at a few places only, so that the
/// geodesic distance runs around each contour instead of along the shape. A bridge must reach
/// the neighbouring contour: none from the last contour of a tube to a branch beside it.
/// Bridges are never cut by max_edge_ratio (they are long by construction).
///
/// With twig_neighbor_count > 0 (and the automatic n), a cloud that is no planar scan and
/// where more than 2 % of the points see their min_neighbor_count nearest along a line gets
/// n = twig_neighbor_count instead: its twigs are lines of points a point or two across (tree
/// scans), and the floor's neighbours reach across to the next twig.
NeighborhoodGraph build_neighborhood_graph(const PointCloud& cloud, int neighbor_count,
                                           int min_neighbor_count, int max_neighbor_count,
                                           double max_edge_ratio = 0.0,
                                           bool bridge_contours = false,
                                           int twig_neighbor_count = 0);

/// Mean length of the graph's edges (0 for a graph without edges).
double mean_edge_length(const NeighborhoodGraph& graph);

/// Mean length of each vertex's edges (0 for an isolated vertex).
std::vector<float> vertex_mean_edge_length(const NeighborhoodGraph& graph);

/// Mean length of each vertex's edges, or its contour gap where that is larger: the local
/// sampling distance (0 for an isolated vertex).
std::vector<float> vertex_spacing(const NeighborhoodGraph& graph);

/// Connected components of a graph, labelled 0.. in order of their smallest vertex.
struct GraphComponents {
  std::vector<std::uint32_t> label;  ///< per vertex
  std::vector<std::uint32_t> size;   ///< per component: number of vertices
  std::size_t count() const { return size.size(); }
};

/// Of a graph stored symmetric, as NeighborhoodGraph is (each edge is read from one row).
GraphComponents find_connected_components(const NeighborhoodGraph& graph);

}  // namespace geoskel
