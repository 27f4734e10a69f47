#pragma once

// Per-point labels: which level band and which skeleton node every input point belongs to.

#include <vector>

#include "geoskel/level_sets.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/result.hpp"
#include "geoskel/sections.hpp"

namespace geoskel::detail {

/// `section_node[s]` is the final node standing for section s; `component_node[c]` the node a
/// point of component c gets when it lies below the first level (its root) or the component
/// has no levels at all.
PointLabels label_points(const GeodesicField& field, const GraphComponents& components,
                         const LevelSets& levels, const Sections& sections,
                         const std::vector<std::int32_t>& section_node,
                         const std::vector<std::int32_t>& component_node);

}  // namespace geoskel::detail
