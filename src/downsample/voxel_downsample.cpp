// Voxel downsampling by sorting: points sorted by (voxel, index), each run of equal voxels
// reduced to the point nearest its centroid. No hash map, so nothing depends on bucket order.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "geoskel/downsample.hpp"
#include "geoskel/error.hpp"

namespace geoskel {
namespace {

using VoxelKey = std::array<std::int64_t, 3>;

Vec3 minimum_corner(const PointCloud& cloud) {
  Vec3 low = cloud.points.front();
  for (const Vec3& p : cloud.points) {
    low.x = std::min(low.x, p.x);
    low.y = std::min(low.y, p.y);
    low.z = std::min(low.z, p.z);
  }
  return low;
}

void check_grid(const PointCloud& cloud, const Vec3& low, double voxel_size) {
  if (!(voxel_size > 0.0) || !std::isfinite(voxel_size))
    throw Error(ErrorKind::kBadParams,
                "--voxel must be a positive size, not " + std::to_string(voxel_size));
  constexpr double kMaxCells = 4.6e18;  // below 2^62
  for (const Vec3& p : cloud.points) {
    if (!is_finite(p)) throw Error(ErrorKind::kBadGeometry, "a point has a non-finite coordinate");
    if ((p.x - low.x) / voxel_size > kMaxCells || (p.y - low.y) / voxel_size > kMaxCells ||
        (p.z - low.z) / voxel_size > kMaxCells)
      throw Error(ErrorKind::kBadParams,
                  "--voxel " + std::to_string(voxel_size) + " is too small for the cloud's extent");
  }
}

VoxelKey key_of(const Vec3& p, const Vec3& low, double voxel_size) {
  return {static_cast<std::int64_t>(std::floor((p.x - low.x) / voxel_size)),
          static_cast<std::int64_t>(std::floor((p.y - low.y) / voxel_size)),
          static_cast<std::int64_t>(std::floor((p.z - low.z) / voxel_size))};
}

bool lexicographic_less(const Vec3& a, const Vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

/// The member of order[begin, end) nearest to their centroid. The members are taken by
/// position (then index), so that neither the centroid's rounding nor a tie depends on the
/// order of the input: on ties the lexicographically smallest position wins, then the lowest
/// index (exact duplicates).
std::uint32_t nearest_to_centroid(const PointCloud& cloud, std::vector<std::uint32_t>& order,
                                  std::size_t begin, std::size_t end) {
  const auto first = order.begin() + static_cast<std::ptrdiff_t>(begin);
  const auto last = order.begin() + static_cast<std::ptrdiff_t>(end);
  std::sort(first, last, [&cloud](std::uint32_t a, std::uint32_t b) {
    const Vec3& p = cloud.points[a];
    const Vec3& q = cloud.points[b];
    if (lexicographic_less(p, q)) return true;
    if (lexicographic_less(q, p)) return false;
    return a < b;
  });
  Vec3 sum;
  for (std::size_t k = begin; k < end; ++k) sum += cloud.points[order[k]];
  const Vec3 centroid = sum / static_cast<double>(end - begin);
  std::uint32_t best = order[begin];
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = begin; k < end; ++k) {
    const double d = distance(cloud.points[order[k]], centroid);
    if (d < best_distance) {
      best_distance = d;
      best = order[k];
    }
  }
  return best;
}

}  // namespace

VoxelSample voxel_downsample(const PointCloud& cloud, double voxel_size) {
  VoxelSample sample;
  if (cloud.empty()) {
    check_grid(cloud, Vec3{}, voxel_size);
    return sample;
  }
  const Vec3 low = minimum_corner(cloud);
  check_grid(cloud, low, voxel_size);
  std::vector<VoxelKey> keys(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) keys[i] = key_of(cloud.points[i], low, voxel_size);
  std::vector<std::uint32_t> order(cloud.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&keys](std::uint32_t a, std::uint32_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  std::vector<std::uint32_t> representative(cloud.size());
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin + 1;
    while (end < order.size() && keys[order[end]] == keys[order[begin]]) ++end;
    const std::uint32_t kept = nearest_to_centroid(cloud, order, begin, end);
    for (std::size_t k = begin; k < end; ++k) representative[order[k]] = kept;
    sample.kept.push_back(kept);
    begin = end;
  }
  std::sort(sample.kept.begin(), sample.kept.end());
  std::vector<std::uint32_t> position(cloud.size(), 0);
  sample.cloud.points.reserve(sample.kept.size());
  for (std::size_t k = 0; k < sample.kept.size(); ++k) {
    position[sample.kept[k]] = static_cast<std::uint32_t>(k);
    sample.cloud.points.push_back(cloud.points[sample.kept[k]]);
  }
  sample.sample_of.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) sample.sample_of[i] = position[representative[i]];
  return sample;
}

PointLabels labels_for_input(const PointLabels& sample_labels, const VoxelSample& sample) {
  const auto spread = [&sample](const auto& values) {
    std::remove_cvref_t<decltype(values)> out;
    if (values.empty()) return out;
    out.reserve(sample.sample_of.size());
    for (const std::uint32_t s : sample.sample_of) out.push_back(values[s]);
    return out;
  };
  PointLabels out;
  out.distance = spread(sample_labels.distance);
  out.level = spread(sample_labels.level);
  out.node = spread(sample_labels.node);
  out.component = spread(sample_labels.component);
  out.fit_distance = spread(sample_labels.fit_distance);
  return out;
}

}  // namespace geoskel
