#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geoskel/fit_score.hpp"
#include "geoskel/params.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Per input point, the decomposition behind the skeleton (the paper's Figures 4 and 6).
struct PointLabels {
  std::vector<double> distance;          ///< geodesic distance to its component's source
  std::vector<std::int32_t> level;       ///< index of the last level d_i <= distance, -1 below d_0
  std::vector<std::int32_t> node;        ///< skeleton node the point belongs to
  std::vector<std::uint32_t> component;  ///< connected component of the neighborhood graph
  /// Signed distance to the skeleton's tube surface in local radii (see fit_score.hpp);
  /// empty when the fit was not computed (Params::compute_fit false). Above
  /// Params::fit_point_limit points only a sample is scored and the others are NaN
  /// (fit_point_limit = 0 scores every point).
  std::vector<double> fit_distance;
};

/// Wall time of one stage of the pipeline.
struct StageTiming {
  std::string stage;
  double seconds = 0.0;
};

/// Per connected component, the values the automatic choices settled on.
struct ComponentReport {
  std::uint32_t point_count = 0;
  std::uint32_t source = 0;   ///< input index of x_s
  double max_distance = 0.0;  ///< d_max
  int level_count = 0;        ///< k as used
  std::uint32_t node_count = 0;
};

/// Everything extract_skeleton produces.
struct Result {
  Skeleton skeleton;
  PointLabels labels;
  /// The parameters as used: neighbor_count is the n chosen, level_count the k of the largest
  /// component (every component's own k is in `components`).
  Params params;
  std::vector<ComponentReport> components;
  double mean_edge_length = 0.0;
  /// Input points left out as outliers, and points of tiny components left out (with the
  /// number of such components). Their labels have node -1.
  std::uint32_t outlier_count = 0;
  std::uint32_t dropped_component_points = 0;
  std::uint32_t dropped_component_count = 0;
  /// The planes of a planar scan (CT contours) recognised in the cloud, whose contours were
  /// then bridged plane to plane (Params::bridge_contours); 0 when it is not one.
  std::uint32_t plane_count = 0;
  /// Edges added to join the parts of the cloud that the graph of order n left apart (gaps in
  /// the scan, bridged at their narrowest; see build_neighborhood_graph); 0 when it was
  /// connected.
  std::uint32_t join_count = 0;
  /// How well the skeleton's tubes fit every input point (outliers and left-out points
  /// included); meaningful only when has_fit (Params::compute_fit).
  FitScore fit;
  bool has_fit = false;
  std::vector<StageTiming> timings;
};

}  // namespace geoskel
