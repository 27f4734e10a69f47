// The fit scored on a fixed sample of the points.

#include <limits>

#include "geoskel/error.hpp"
#include "geoskel/fit_score.hpp"

namespace geoskel {
namespace {

/// splitmix64's finalizer: consecutive indices map to unrelated values.
std::uint64_t mixed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

bool in_fit_sample(std::size_t index, std::size_t stride) {
  return stride <= 1 || mixed(index) % stride == 0;
}

std::vector<double> sampled_fit_distances(const PointCloud& cloud, const Skeleton& skeleton,
                                          std::span<const std::int32_t> near_node,
                                          std::size_t max_points) {
  if (max_points == 0 || cloud.size() <= max_points) {
    return fit_distances(cloud, skeleton, near_node);
  }
  if (!near_node.empty() && near_node.size() != cloud.size()) {
    throw Error(ErrorKind::kBadParams, "fit_distances: one near node per point is needed");
  }
  // Picked by a hash of the index, not every m-th point: a file in scan-line order whose lines
  // are a multiple of m points long would give every m-th point in the same few columns.
  const std::size_t stride = (cloud.size() + max_points - 1) / max_points;
  PointCloud sample;
  std::vector<std::int32_t> sample_near;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!in_fit_sample(i, stride)) continue;
    index.push_back(i);
    sample.points.push_back(cloud.points[i]);
    if (!near_node.empty()) sample_near.push_back(near_node[i]);
  }
  const std::vector<double> scored = fit_distances(sample, skeleton, sample_near);
  std::vector<double> out(cloud.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < scored.size(); ++k) out[index[k]] = scored[k];
  return out;
}

}  // namespace geoskel
