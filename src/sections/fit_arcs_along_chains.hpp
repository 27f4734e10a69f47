#pragma once

#include "geoskel/level_sets.hpp"
#include "geoskel/point_cloud.hpp"
#include "geoskel/sections.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

/// Where a node of link_sections' skeleton (node i is section i) lies on a chain whose
/// cylinder fits agree (a stretch of tube, whole or seen from one side, cut straight or
/// obliquely by its levels): the axis point of its section and the tube's radius.
struct ArcCentre {
  bool valid = false;
  Vec3 from;  ///< the node's position as linked
  Vec3 centre;
  double radius = 0.0;
};

std::vector<ArcCentre> fit_arcs_along_chains(const PointCloud& cloud, const LevelSets& levels,
                                             const Sections& sections, const Skeleton& skeleton);

/// Moves each refined node that is still where a valid arc's node was linked (not moved by the
/// refine stage; it may hold other linked nodes too, such as the pruned spurs mapped onto it)
/// to the arc's centre, with its radius. `remap` maps linked nodes to refined ones (-1:
/// removed). Returns, per refined node, whether it moved.
std::vector<bool> move_nodes_to_arc_centres(const std::vector<ArcCentre>& arcs,
                                            const std::vector<std::int32_t>& remap,
                                            Skeleton& skeleton);

}  // namespace geoskel::detail
