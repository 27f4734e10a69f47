#pragma once

// Curves as weighted point samples: how score_skeleton turns lengths into averages.

#include <utility>
#include <vector>

#include "evaluate/segment_index.hpp"

namespace geoskel::evaluate {

/// Sampling step along a curve, as a fraction of the reference's local radius: fine enough
/// that a sample's distance differs from its piece's by at most 0.05 r.
inline constexpr double kSampleStepInRadii = 0.1;

/// A point standing for a piece of curve of the given length.
struct WeightedSample {
  Vec3 position;
  double weight = 0.0;
};

/// Midpoints of pieces of length <= kSampleStepInRadii x the smaller end radius along every
/// segment (fallback_step where that radius is unusable), weighted by the piece length; a point
/// segment gives one sample weighing one step.
std::vector<WeightedSample> sample_segments(const std::vector<RadiusSegment>& segments,
                                            double fallback_step);

/// Smallest value whose cumulative weight reaches `share` of the total; +inf when empty.
double weighted_quantile(std::vector<std::pair<double, double>> values_and_weights, double share);

}  // namespace geoskel::evaluate
