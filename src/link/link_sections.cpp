// Paper §4: the centroids of successive levels are connected along the geodesic tree. The
// parent of a section is found by walking down the geodesic paths of its crossings to the
// previous level.

#include <algorithm>

#include "geoskel/link_sections.hpp"
#include "link/tree_edge_crossings.hpp"

namespace geoskel {
namespace {

/// The section of level `level` that the crossing lies above: its own edge when that edge
/// also spans d_level, otherwise the geodesic path down from its lower endpoint.
std::uint32_t section_under_crossing(const Crossing& crossing, std::uint32_t level,
                                     const LevelSets& levels, const Sections& sections,
                                     const GeodesicField& field,
                                     const detail::TreeEdgeCrossings& index) {
  if (field.distance[crossing.lower] < levels.values[level]) {
    const std::uint32_t c = levels.find_crossing(level, crossing.lower, crossing.upper);
    return c == kNoVertex ? kNoVertex : sections.crossing_section[c];
  }
  return detail::section_below(crossing.lower, level, levels, sections, field, index);
}

/// The walk of section_below, finding each crossing with `find(level, p, w)`.
template <class Find>
std::uint32_t walk_down(std::uint32_t vertex, std::uint32_t level, const LevelSets& levels,
                        const Sections& sections, const GeodesicField& field, const Find& find) {
  const double value = levels.values[level];
  std::uint32_t w = vertex;
  if (!(field.distance[w] >= value)) return kNoVertex;
  for (std::uint32_t p = field.predecessor[w]; p != kNoVertex; w = p, p = field.predecessor[w]) {
    if (field.distance[p] < value) {
      const std::uint32_t c = find(level, p, w);
      return c == kNoVertex ? kNoVertex : sections.crossing_section[c];
    }
  }
  return kNoVertex;
}

/// The most frequent vote, ties to the smaller section; kNoVertex when there is none.
std::uint32_t majority(std::vector<std::uint32_t>& votes) {
  std::sort(votes.begin(), votes.end());
  std::uint32_t best = kNoVertex;
  std::size_t best_count = 0;
  for (std::size_t i = 0; i < votes.size();) {
    std::size_t j = i;
    while (j < votes.size() && votes[j] == votes[i]) ++j;
    if (votes[i] != kNoVertex && j - i > best_count) {
      best = votes[i];
      best_count = j - i;
    }
    i = j;
  }
  return best;
}

/// Parents of the sections of one level above the component's first level.
void link_level(std::uint32_t level, const LevelSets& levels, const Sections& sections,
                const GeodesicField& field, const detail::TreeEdgeCrossings& index,
                std::vector<std::int32_t>& parent) {
  const std::uint32_t first_section = sections.level_offsets[level];
  const std::uint32_t section_count = sections.level_offsets[level + 1] - first_section;
  std::vector<std::vector<std::uint32_t>> votes(section_count);
  for (std::uint32_t c = levels.offsets[level]; c < levels.offsets[level + 1]; ++c) {
    const std::uint32_t below =
        section_under_crossing(levels.crossings[c], level - 1, levels, sections, field, index);
    votes[sections.crossing_section[c] - first_section].push_back(below);
  }
  for (std::uint32_t s = 0; s < section_count; ++s) {
    const std::uint32_t winner = majority(votes[s]);
    parent[first_section + s] = winner == kNoVertex ? -1 : static_cast<std::int32_t>(winner);
  }
}

/// A component's first level normally holds one section around the source; any other one
/// (noise, a split cap) hangs from the largest so the component stays one tree.
void link_first_level(std::uint32_t level, const Sections& sections,
                      std::vector<std::int32_t>& parent) {
  const std::uint32_t first = sections.level_offsets[level];
  const std::uint32_t last = sections.level_offsets[level + 1];
  std::uint32_t largest = first;
  for (std::uint32_t s = first; s < last; ++s) {
    if (sections.sections[s].crossing_count > sections.sections[largest].crossing_count)
      largest = s;
  }
  for (std::uint32_t s = first; s < last; ++s) {
    parent[s] = s == largest ? -1 : static_cast<std::int32_t>(largest);
  }
}

}  // namespace

std::uint32_t section_below(std::uint32_t vertex, std::uint32_t level, const LevelSets& levels,
                            const Sections& sections, const GeodesicField& field) {
  return walk_down(vertex, level, levels, sections, field,
                   [&levels](std::uint32_t l, std::uint32_t p, std::uint32_t w) {
                     return levels.find_crossing(l, p, w);
                   });
}

namespace detail {

std::uint32_t section_below(std::uint32_t vertex, std::uint32_t level, const LevelSets& levels,
                            const Sections& sections, const GeodesicField& field,
                            const TreeEdgeCrossings& index) {
  return walk_down(
      vertex, level, levels, sections, field,
      [&index](std::uint32_t l, std::uint32_t p, std::uint32_t w) { return index.find(l, p, w); });
}

}  // namespace detail

Skeleton link_sections(const LevelSets& levels, const Sections& sections,
                       const GeodesicField& field) {
  std::vector<std::int32_t> parent(sections.sections.size(), -1);
  const detail::TreeEdgeCrossings index(levels, field);
  const auto level_count = static_cast<std::int64_t>(levels.level_count());
#pragma omp parallel for schedule(dynamic, 8)
  for (std::int64_t l = 0; l < level_count; ++l) {
    const auto level = static_cast<std::uint32_t>(l);
    const std::uint32_t component = levels.level_component[level];
    if (level == levels.component_first_level[component]) {
      link_first_level(level, sections, parent);
    } else {
      link_level(level, levels, sections, field, index, parent);
    }
  }
  Skeleton skeleton;
  skeleton.nodes.resize(sections.sections.size());
  for (std::size_t s = 0; s < sections.sections.size(); ++s) {
    const Section& section = sections.sections[s];
    const std::uint32_t component = levels.level_component[section.level];
    SkeletonNode& node = skeleton.nodes[s];
    node.position = section.centre;
    node.radius = section.radius;
    node.parent = parent[s];
    node.level = static_cast<std::int32_t>(section.level - levels.component_first_level[component]);
    node.component = component;
  }
  return skeleton;
}

}  // namespace geoskel
