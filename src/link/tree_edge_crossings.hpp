#pragma once

// The crossings of the geodesic tree's edges, found in O(1): the walks down the tree (linking
// a section to the one below it, labelling a point with its section) ask for the crossing of
// the edge (predecessor(w), w) with a level, which LevelSets::find_crossing finds by a binary
// search over the level's crossings (5 % of a run at ten million points, measured).

#include <cstdint>
#include <vector>

#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/sections.hpp"

namespace geoskel::detail {

class TreeEdgeCrossings {
 public:
  TreeEdgeCrossings(const LevelSets& levels, const GeodesicField& field);

  /// levels.find_crossing(level, predecessor(w), w), for the edge into w of the geodesic tree.
  std::uint32_t find(std::uint32_t level, std::uint32_t predecessor, std::uint32_t w) const {
    const std::uint32_t c = first_[w];
    if (c != kNoVertex && c >= levels_.offsets[level] && c < levels_.offsets[level + 1]) return c;
    // Not the first level the edge crosses (an edge longer than the level spacing), or an
    // edge that crosses none: the search.
    return levels_.find_crossing(level, predecessor, w);
  }

 private:
  const LevelSets& levels_;
  /// Per vertex w, the crossing of the tree edge into w with the first level above its lower
  /// end, or kNoVertex.
  std::vector<std::uint32_t> first_;
};

/// geoskel::section_below with the tree's crossings looked up in `index`.
std::uint32_t section_below(std::uint32_t vertex, std::uint32_t level, const LevelSets& levels,
                            const Sections& sections, const GeodesicField& field,
                            const TreeEdgeCrossings& index);

}  // namespace geoskel::detail
