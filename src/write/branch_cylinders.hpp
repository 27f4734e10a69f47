// The radius of each edge of a branch seen as a cylinder, shared by the cylinder table and the
// branch polylines so that the two agree: the mean of its two nodes' radii, except the first
// edge of a branch leaving a branch node, which takes its end node's radius, since the branch
// node's section belongs to (and measures) the parent branch.
#pragma once

#include <cstddef>

#include "geoskel/branches.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

/// Radius of the edge from branch.nodes[edge] to branch.nodes[edge + 1].
inline double cylinder_radius(const Skeleton& skeleton, const Branch& branch, std::size_t edge) {
  const double end = skeleton.nodes[branch.nodes[edge + 1]].radius;
  if (edge == 0 && branch.parent >= 0) return end;
  return 0.5 * (skeleton.nodes[branch.nodes[edge]].radius + end);
}

/// Length-weighted mean of the branch's cylinder radii; a one-node branch (or one of zero
/// length) gives the mean of its nodes' radii.
inline double branch_mean_radius(const Skeleton& skeleton, const Branch& branch) {
  double weighted = 0.0, length = 0.0;
  for (std::size_t e = 0; e + 1 < branch.nodes.size(); ++e) {
    const double l = distance(skeleton.nodes[branch.nodes[e]].position,
                              skeleton.nodes[branch.nodes[e + 1]].position);
    weighted += l * cylinder_radius(skeleton, branch, e);
    length += l;
  }
  if (length > 0.0) return weighted / length;
  double sum = 0.0;
  for (const std::uint32_t node : branch.nodes) sum += skeleton.nodes[node].radius;
  return branch.nodes.empty() ? 0.0 : sum / static_cast<double>(branch.nodes.size());
}

}  // namespace geoskel::detail
