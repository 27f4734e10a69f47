// A point belongs to the section that its geodesic path meets at the last level below it, the
// same walk that links sections to their parents.

#include <algorithm>
#include <cmath>

#include "link/tree_edge_crossings.hpp"
#include "pipeline/label_points.hpp"

namespace geoskel::detail {

PointLabels label_points(const GeodesicField& field, const GraphComponents& components,
                         const LevelSets& levels, const Sections& sections,
                         const std::vector<std::int32_t>& section_node,
                         const std::vector<std::int32_t>& component_node) {
  const std::size_t count = field.distance.size();
  PointLabels labels;
  labels.distance = field.distance;
  labels.component = components.label;
  labels.level.assign(count, -1);
  labels.node.assign(count, -1);
  const TreeEdgeCrossings index(levels, field);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto v = static_cast<std::size_t>(s);
    const std::uint32_t c = components.label[v];
    const double* first = levels.values.data() + levels.component_first_level[c];
    const double* last = levels.values.data() + levels.component_first_level[c + 1];
    const double d = field.distance[v];
    const auto above = static_cast<std::int32_t>(std::upper_bound(first, last, d) - first);
    labels.level[v] = above - 1;
    labels.node[v] = component_node[c];
    if (above == 0) continue;
    const auto level = static_cast<std::uint32_t>(levels.component_first_level[c] +
                                                  static_cast<std::uint32_t>(above) - 1);
    const std::uint32_t section =
        section_below(static_cast<std::uint32_t>(v), level, levels, sections, field, index);
    if (section != kNoVertex && section_node[section] >= 0) labels.node[v] = section_node[section];
  }
  return labels;
}

}  // namespace geoskel::detail
