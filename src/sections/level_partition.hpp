#pragma once

// The two rules that split one level set into pieces, each returning a dense label per
// crossing (0.., in order of each piece's first crossing).

#include <cstdint>
#include <span>
#include <vector>

#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/point_cloud.hpp"
#include "geoskel/vec3.hpp"

namespace geoskel::detail {

/// The paper's rule: 2-NN graph of the crossings, edges longer than cut_factor times the
/// median second-neighbour distance removed.
std::vector<std::uint32_t> partition_by_paper_rule(std::span<const Vec3> positions,
                                                   double cut_factor, std::uint32_t& count);

/// Crossings a and b are joined when |a - b| <= cut_factor * the length of the graph edge
/// under a (or under b): the scale is the local sampling distance.
std::vector<std::uint32_t> partition_by_edge_radius(std::span<const Vec3> positions,
                                                    std::span<const Crossing> crossings,
                                                    double cut_factor, std::uint32_t& count);

/// Crossings whose graph edges share an endpoint are joined: the level set's pieces as the
/// neighborhood graph itself connects them.
std::vector<std::uint32_t> partition_by_shared_vertex(std::span<const Crossing> crossings,
                                                      std::uint32_t& count);

/// Sections as components of the band of the neighborhood graph around each level: the
/// vertices v with |d(v) - d_i| < cut_factor * (mean length of v's edges), joined by the graph
/// edges between them; each crossing takes the component of an endpoint in the band. With
/// `split_straddling`, a section that is no ring but whose crossings fall into whole rings
/// apart in a band 0.75 as wide is split along them (two tubes closer than the band is wide).
/// Returns one label vector per level (dense, in order of each label's first crossing).
std::vector<std::vector<std::uint32_t>> partition_by_graph_band(
    const PointCloud& cloud, const NeighborhoodGraph& graph, const GraphComponents& components,
    const GeodesicField& field, const LevelSets& levels, double cut_factor, bool split_straddling,
    std::vector<std::uint32_t>& counts);

}  // namespace geoskel::detail
