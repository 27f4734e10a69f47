// Morton order of a cloud: 21 bits per axis over its bounding box, interleaved.

#include "detail/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "detail/parallel_buckets.hpp"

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

// Top bits of the code that split the sort into independent buckets.
constexpr int kBucketBits = 12;

}  // namespace

std::vector<std::uint64_t> morton_codes(std::span<const Vec3> points) {
  return morton_codes(points, bounding_box(points));
}

std::vector<std::uint64_t> morton_codes(std::span<const Vec3> points, const Bounds& box) {
  const std::size_t count = points.size();
  const Vec3& low = box.low;
  const Vec3& high = box.high;
  constexpr double kLastCell = static_cast<double>((1u << kMortonBits) - 1);
  const double extent = std::max({high.x - low.x, high.y - low.y, high.z - low.z});
  const double scale = extent > 0.0 ? kLastCell / extent : 0.0;
  // Written out rather than std::clamp so that a NaN (a cloud nobody validated) lands in cell
  // 0 instead of reaching the float-to-integer cast.
  auto cell = [&](double value, double origin) {
    const double t = (value - origin) * scale;
    return t > 0.0 ? static_cast<std::uint64_t>(std::min(t, kLastCell)) : std::uint64_t{0};
  };
  std::vector<std::uint64_t> codes(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const Vec3& p = points[static_cast<std::size_t>(s)];
    codes[static_cast<std::size_t>(s)] = spread_bits(cell(p.x, low.x)) |
                                         spread_bits(cell(p.y, low.y)) << 1 |
                                         spread_bits(cell(p.z, low.z)) << 2;
  }
  return codes;
}

std::vector<std::uint32_t> order_by_code(const std::vector<std::uint64_t>& codes) {
  const std::size_t count = codes.size();
  std::vector<std::uint32_t> order(count);
  if (std::is_sorted(codes.begin(), codes.end())) {
    // Already along the curve (a cloud the pipeline has reordered): nothing to sort.
    for (std::size_t k = 0; k < count; ++k) order[k] = static_cast<std::uint32_t>(k);
    return order;
  }
  // The (code, index) pairs are dealt into buckets by the code's top bits, and the buckets
  // are then sorted on their own, in parallel. Pairs are distinct, so the order is the same
  // as one sort of all of them, whatever the number of threads.
  constexpr int kShift = 3 * kMortonBits - kBucketBits;
  std::vector<std::uint64_t> start;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  bucket_in_order(
      count, std::size_t{1} << kBucketBits,
      [&](std::size_t begin, std::size_t end, const auto& emit) {
        for (std::size_t i = begin; i < end; ++i) {
          emit(static_cast<std::size_t>(codes[i] >> kShift), [&, i] {
            return std::pair{codes[i], static_cast<std::uint32_t>(i)};
          });
        }
      },
      start, keyed, std::numeric_limits<std::uint64_t>::max());
  const auto bucket_count = static_cast<std::int64_t>(start.size() - 1);
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t b = 0; b < bucket_count; ++b) {
    const auto bucket = static_cast<std::size_t>(b);
    std::sort(keyed.begin() + static_cast<std::ptrdiff_t>(start[bucket]),
              keyed.begin() + static_cast<std::ptrdiff_t>(start[bucket + 1]));
  }
  for (std::size_t k = 0; k < count; ++k) order[k] = keyed[k].second;
  return order;
}

std::vector<std::uint32_t> spatial_order(const PointCloud& cloud) {
  return order_by_code(morton_codes(cloud.points));
}

}  // namespace geoskel::detail
