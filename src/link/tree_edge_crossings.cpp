#include "link/tree_edge_crossings.hpp"

namespace geoskel::detail {

TreeEdgeCrossings::TreeEdgeCrossings(const LevelSets& levels, const GeodesicField& field)
    : levels_(levels), first_(field.distance.size(), kNoVertex) {
  const auto level_count = static_cast<std::int64_t>(levels.level_count());
  // Each tree edge has one first level, so each vertex is written by one crossing only and the
  // levels can be scanned in parallel.
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t l = 0; l < level_count; ++l) {
    const auto level = static_cast<std::uint32_t>(l);
    const std::uint32_t component = levels.level_component[level];
    const bool first_of_component = level == levels.component_first_level[component];
    for (std::uint32_t c = levels.offsets[level]; c < levels.offsets[level + 1]; ++c) {
      const Crossing& crossing = levels.crossings[c];
      if (field.predecessor[crossing.upper] != crossing.lower) continue;
      // Crossings are du < d_level <= dv: this is the edge's first level when the level below
      // is at or under du.
      if (first_of_component || levels.values[level - 1] <= field.distance[crossing.lower])
        first_[crossing.upper] = c;
    }
  }
}

}  // namespace geoskel::detail
