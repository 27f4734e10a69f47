// The fit scored on an evenly strided sample of the points.

#include <limits>

#include "geoskel/error.hpp"
#include "geoskel/fit_score.hpp"

namespace geoskel {

std::vector<double> sampled_fit_distances(const PointCloud& cloud, const Skeleton& skeleton,
                                          std::span<const std::int32_t> near_node,
                                          std::size_t max_points) {
  if (max_points == 0 || cloud.size() <= max_points) {
    return fit_distances(cloud, skeleton, near_node);
  }
  if (!near_node.empty() && near_node.size() != cloud.size()) {
    throw Error(ErrorKind::kBadParams, "fit_distances: one near node per point is needed");
  }
  // A stride, not a random draw: the same points every run, spread over the whole input.
  const std::size_t stride = (cloud.size() + max_points - 1) / max_points;
  PointCloud sample;
  std::vector<std::int32_t> sample_near;
  sample.points.reserve(cloud.size() / stride + 1);
  for (std::size_t i = 0; i < cloud.size(); i += stride) {
    sample.points.push_back(cloud.points[i]);
    if (!near_node.empty()) sample_near.push_back(near_node[i]);
  }
  const std::vector<double> scored = fit_distances(sample, skeleton, sample_near);
  std::vector<double> out(cloud.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < scored.size(); ++k) out[k * stride] = scored[k];
  return out;
}

}  // namespace geoskel
