// What every fuzz target shares: the libFuzzer entry point's signature, and the checks that a
// reader's result is sane. A target may throw only geoskel::Error; anything else (another
// exception, a crash, a sanitizer report, a broken invariant) is a bug that the fuzzer reports.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "geoskel/point_cloud.hpp"
#include "geoskel/skeleton.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace geoskel::fuzz {

inline std::string_view as_bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Aborts (a finding) unless `condition` holds: readers promise this of what they return.
inline void require(bool condition) {
  if (!condition) std::abort();
}

/// A read cloud has only finite points (NaN and infinity are refused or dropped).
inline void check_cloud(const PointCloud& cloud) {
  for (const Vec3& p : cloud.points) require(is_finite(p));
}

/// A read skeleton is a forest: every parent is an earlier-or-later valid index, never itself,
/// and following parents from any node ends at a root.
inline void check_skeleton(const Skeleton& skeleton) {
  const auto count = static_cast<std::int64_t>(skeleton.size());
  for (const SkeletonNode& node : skeleton.nodes) {
    require(node.parent >= -1 && node.parent < count);
    require(is_finite(node.position) && std::isfinite(node.radius));
  }
  for (std::int64_t start = 0; start < count; ++start) {
    std::int64_t at = start;
    for (std::int64_t steps = 0; at >= 0; ++steps) {
      require(steps <= count);  // a cycle
      at = skeleton.nodes[static_cast<std::size_t>(at)].parent;
    }
  }
}

}  // namespace geoskel::fuzz
