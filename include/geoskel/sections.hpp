#pragma once

#include <cstdint>
#include <vector>

#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/params.hpp"
#include "geoskel/point_cloud.hpp"

namespace geoskel {

/// One connected piece S_{i,j} of a level set: a cross-section of one tubular part.
struct Section {
  std::uint32_t level = 0;
  std::uint32_t crossing_count = 0;
  Vec3 centroid;        ///< barycenter of its crossings (the paper's axis point)
  Vec3 centre;          ///< axis point: the centre of a circle fitted to the crossings in their
                        ///< plane where that fit is trusted, else the barycenter
  double radius = 0.0;  ///< median distance of its crossings to the centre
};

/// The sections of every level, in level order; within a level, in order of each section's
/// first crossing.
struct Sections {
  std::vector<Section> sections;
  std::vector<std::uint32_t> level_offsets;     ///< size levels + 1
  std::vector<std::uint32_t> crossing_section;  ///< per crossing of the LevelSets
};

/// Splits every level set into sections by `rule` with threshold `cut_factor` (see
/// SectionRule). With `fit_circles`, each section's axis point is the centre of a circle fitted
/// to its crossings (right for a ring seen from one side, whose barycenter is 0.64 r off the
/// axis) wherever the fit looks like an arc of a tube. Levels are processed in parallel; the result
/// does not depend on threads.
Sections split_sections(const PointCloud& cloud, const NeighborhoodGraph& graph,
                        const GraphComponents& components, const GeodesicField& field,
                        const LevelSets& levels, SectionRule rule, double cut_factor,
                        bool fit_circles = true);

/// Position of a crossing.
Vec3 crossing_position(const PointCloud& cloud, const Crossing& crossing);

}  // namespace geoskel
