// Morton order of a cloud: 21 bits per axis over its bounding box, interleaved.

#include "detail/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace geoskel::detail {
namespace {

/// Spreads the low 21 bits of v so that two zero bits separate each.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1FFFFF;
  v = (v | v << 32) & 0x1F00000000FFFFull;
  v = (v | v << 16) & 0x1F0000FF0000FFull;
  v = (v | v << 8) & 0x100F00F00F00F00Full;
  v = (v | v << 4) & 0x10C30C30C30C30C3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

}  // namespace

std::vector<std::uint32_t> spatial_order(const PointCloud& cloud) {
  const std::size_t count = cloud.size();
  Vec3 low = cloud.points.empty() ? Vec3{} : cloud.points[0];
  Vec3 high = low;
  for (const Vec3& p : cloud.points) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  const double extent = std::max({high.x - low.x, high.y - low.y, high.z - low.z});
  const double scale = extent > 0.0 ? static_cast<double>((1u << 21) - 1) / extent : 0.0;
  auto cell = [&](double value, double origin) {
    return static_cast<std::uint64_t>(std::clamp((value - origin) * scale, 0.0, 2097151.0));
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    const Vec3& p = cloud.points[i];
    const std::uint64_t code = spread_bits(cell(p.x, low.x)) | spread_bits(cell(p.y, low.y)) << 1 |
                               spread_bits(cell(p.z, low.z)) << 2;
    keyed[i] = {code, static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(count);
  for (std::size_t k = 0; k < count; ++k) order[k] = keyed[k].second;
  return order;
}

}  // namespace geoskel::detail
