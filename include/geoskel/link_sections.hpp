#pragma once

#include <cstdint>
#include <vector>

#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/sections.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// The section of level `level` met by walking from `vertex` down its geodesic path toward the
/// source: the section holding the crossing of the first path edge that spans d_level.
/// Returns kNoVertex when the path never crosses that level (vertex already below it).
std::uint32_t section_below(std::uint32_t vertex, std::uint32_t level, const LevelSets& levels,
                            const Sections& sections, const GeodesicField& field);

/// Connects the centroids of successive levels (paper §4): the parent of section S_{i,j} is
/// the section of S_{i-1} met by following the geodesic path of its crossings down to level
/// i-1 (a majority vote over its crossings, ties to the lower index). Node i of the returned
/// skeleton is section i; first-level sections are roots.
Skeleton link_sections(const LevelSets& levels, const Sections& sections,
                       const GeodesicField& field);

}  // namespace geoskel
