#pragma once

#include <cstddef>
#include <vector>

#include "geoskel/vec3.hpp"

namespace geoskel::test {

/// One vertex of a known centerline: a point on the axis and the tube radius there.
struct CenterlineNode {
  Vec3 position;
  double radius = 1.0;  ///< tube radius at this vertex, cloud units, > 0
  int parent = -1;      ///< index of the previous vertex, -1 at the root; always < own index
};

/// The ground-truth axis of a synthetic shape: a tree of polylines with a radius per vertex,
/// parents first. The builders sample it densely (vertex spacing <= 0.1 x the local radius), so
/// the metrics can treat its edges (parent -> child) as the exact curve.
struct Centerline {
  std::vector<CenterlineNode> nodes;
};

/// Degree of every vertex in the undirected tree: children + (parent >= 0).
std::vector<std::size_t> centerline_degrees(const Centerline& centerline);

/// Branch nodes of the truth: vertices of degree >= 3 in the undirected tree. A root with two
/// children has degree 2 (it is the middle of a curve), so it is not a branch node.
std::size_t truth_branch_node_count(const Centerline& centerline);

/// Endpoints of the truth: vertices of degree 1 (the tips, and the root when it has one child).
/// A lone vertex (degree 0) is not counted; the builders never make one.
std::size_t truth_endpoint_count(const Centerline& centerline);

/// Total length of the centerline's edges.
double centerline_length(const Centerline& centerline);

}  // namespace geoskel::test
