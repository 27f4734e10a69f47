#pragma once

#include "geoskel/level_sets.hpp"
#include "geoskel/point_cloud.hpp"
#include "geoskel/sections.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

/// Where a node of link_sections' skeleton (node i is section i) is a short arc of its tube
/// (a branch seen from one side, under about 155 degrees of its ring) whose neighbours along
/// the tube agree with its circle: the circle's centre and radius.
struct ArcCentre {
  bool valid = false;
  Vec3 from;  ///< the node's position as linked (its section's barycenter)
  Vec3 centre;
  double radius = 0.0;
};

std::vector<ArcCentre> fit_arcs_along_chains(const PointCloud& cloud, const LevelSets& levels,
                                             const Sections& sections, const Skeleton& skeleton);

/// Moves each refined node that is still where a valid arc's node was linked (not merged or
/// moved by the refine stage) to the arc's centre, with its radius. `remap` maps linked nodes
/// to refined ones (-1: removed).
void move_nodes_to_arc_centres(const std::vector<ArcCentre>& arcs,
                               const std::vector<std::int32_t>& remap, Skeleton& skeleton);

}  // namespace geoskel::detail
