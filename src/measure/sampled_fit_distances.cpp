// The fit scored on a fixed sample of the points.

#include <limits>

#include "geoskel/fit_score.hpp"
#include "measure/fit_distances_at.hpp"

namespace geoskel {
namespace {

/// splitmix64's finalizer: consecutive indices map to unrelated values.
std::uint64_t mixed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// The indices i < count with in_fit_sample(i, stride), in order. The hashes are found in
/// parallel; the serial pass only gathers.
std::vector<std::size_t> sample_indices(std::size_t count, std::size_t stride) {
  std::vector<char> picked(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    picked[i] = in_fit_sample(i, stride) ? 1 : 0;
  }
  std::vector<std::size_t> sample;
  sample.reserve(count / stride + count / (4 * stride) + 16);
  for (std::size_t i = 0; i < count; ++i) {
    if (picked[i] != 0) sample.push_back(i);
  }
  return sample;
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
  // Picked by a hash of the index, not every m-th point: a file in scan-line order whose lines
  // are a multiple of m points long would give every m-th point in the same few columns.
  const std::size_t stride = (cloud.size() + max_points - 1) / max_points;
  const std::vector<std::size_t> sample = sample_indices(cloud.size(), stride);
  std::vector<double> out(cloud.size(), std::numeric_limits<double>::quiet_NaN());
  detail::fit_distances_at(cloud, skeleton, near_node, sample, out);
  return out;
}

}  // namespace geoskel
