#pragma once

#include <cstdint>
#include <vector>

#include "geoskel/default_init_allocator.hpp"
#include "geoskel/geodesic_field.hpp"
#include "geoskel/neighborhood_graph.hpp"

namespace geoskel {

/// One point of a level set: where a graph edge crosses the level's distance d_i, the distance
/// map being linear along the edge (paper §4). d(lower) < d_i <= d(upper). A plain struct
/// without default member values, so that LevelSets::crossings can be sized without a serial
/// zero fill; `Crossing{}` is all zeros, a bare `Crossing c;` is uninitialised.
struct Crossing {
  std::uint32_t lower;  ///< endpoint nearer the source
  std::uint32_t upper;  ///< endpoint farther from the source
  float t;              ///< the crossing is lerp(points[lower], points[upper], t)
  float edge_length;    ///< length of the edge, the local sampling distance
};

/// The k level sets S_1..S_k of every connected component, all components' levels concatenated:
/// component c owns levels [component_first_level[c], component_first_level[c + 1]).
struct LevelSets {
  std::vector<double> values;                        ///< d_i per level
  std::vector<std::uint32_t> level_component;        ///< component of each level
  std::vector<std::uint32_t> component_first_level;  ///< size components + 1
  std::vector<std::uint32_t> offsets;                ///< size levels + 1: crossings of level L are
                                                     ///< crossings[offsets[L] .. offsets[L + 1])
  /// By level, then by (lower, upper). Written by all threads at once into storage that was
  /// not zeroed first: at 1M points the zero fill took 0.2 s of one thread (first touches of
  /// fresh pages), a tenth of the run.
  DefaultInitVector<Crossing> crossings;

  std::size_t level_count() const { return values.size(); }
  /// Index of the crossing of edge (lower, upper) with level `level`, or kNoVertex.
  std::uint32_t find_crossing(std::uint32_t level, std::uint32_t lower, std::uint32_t upper) const;
};

/// Number of levels and their spread within one component.
struct LevelSpacing {
  int level_count = 0;  ///< k; 0 applies the paper's rule d_max / mean edge length
  double alpha = 0.03;  ///< first level at alpha * d_max
  double beta = 0.97;   ///< last level at beta * d_max
};

/// The levels d_1..d_k of one component whose largest distance is d_max, uniformly spread over
/// [alpha d_max, beta d_max]. k = 1 gives the middle of that interval.
std::vector<double> level_values(double max_distance, double mean_edge_length,
                                 const LevelSpacing& spacing);

/// Extracts the level sets of every component: every edge of the graph crossing every d_i.
LevelSets extract_level_sets(const NeighborhoodGraph& graph, const GeodesicField& field,
                             const GraphComponents& components, const LevelSpacing& spacing);

}  // namespace geoskel
