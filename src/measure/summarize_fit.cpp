// The summary of a fit: median, 95th percentile and far share of the distances' magnitudes.

#include <cmath>
#include <limits>

#include "detail/median.hpp"
#include "geoskel/fit_score.hpp"

namespace geoskel {

FitScore summarize_fit(std::span<const double> distances, double far_threshold_r) {
  FitScore score;
  score.far_threshold_r = far_threshold_r;
  std::vector<double> magnitudes;
  magnitudes.reserve(distances.size());
  std::size_t far = 0;
  for (const double d : distances) {
    if (std::isnan(d)) continue;
    magnitudes.push_back(std::abs(d));
    if (std::abs(d) > far_threshold_r) ++far;
  }
  score.point_count = magnitudes.size();
  if (magnitudes.empty()) {
    score.median_r = score.p95_r = std::numeric_limits<double>::quiet_NaN();
    return score;
  }
  const std::size_t last = magnitudes.size() - 1;
  score.p95_r = detail::element_of_rank(
      magnitudes, static_cast<std::size_t>(0.95 * static_cast<double>(last) + 0.5));
  score.median_r = detail::element_of_rank(magnitudes, last / 2);
  score.far_share = static_cast<double>(far) / static_cast<double>(magnitudes.size());
  return score;
}

FitScore fit_score(const PointCloud& cloud, const Skeleton& skeleton) {
  const std::vector<double> distances = fit_distances(cloud, skeleton);
  return summarize_fit(distances);
}

}  // namespace geoskel
