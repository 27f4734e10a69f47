#include "evaluate/curve_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace geoskel::evaluate {

std::vector<WeightedSample> sample_segments(const std::vector<RadiusSegment>& segments,
                                            double fallback_step) {
  std::vector<WeightedSample> samples;
  for (const auto& s : segments) {
    const double local = kSampleStepInRadii * std::min(s.radius_a, s.radius_b);
    const double step = local > 0.0 && std::isfinite(local) ? local : fallback_step;
    const double length = distance(s.a, s.b);
    if (!(length > 0.0) || !std::isfinite(length)) {
      samples.push_back({s.a, step});
      continue;
    }
    const double pieces = std::clamp(std::ceil(length / step), 1.0, 1e5);
    const auto count = static_cast<std::size_t>(pieces);
    for (std::size_t k = 0; k < count; ++k) {
      const double t = (static_cast<double>(k) + 0.5) / pieces;
      samples.push_back({lerp(s.a, s.b, t), length / pieces});
    }
  }
  return samples;
}

double weighted_quantile(std::vector<std::pair<double, double>> values_and_weights, double share) {
  if (values_and_weights.empty()) return std::numeric_limits<double>::infinity();
  std::sort(values_and_weights.begin(), values_and_weights.end());
  double total = 0.0;
  for (const auto& [value, weight] : values_and_weights) total += weight;
  double cumulative = 0.0;
  for (const auto& [value, weight] : values_and_weights) {
    cumulative += weight;
    if (cumulative >= share * total) return value;
  }
  return values_and_weights.back().first;
}

}  // namespace geoskel::evaluate
