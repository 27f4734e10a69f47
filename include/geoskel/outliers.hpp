#pragma once

#include <cstdint>
#include <vector>

#include "geoskel/point_cloud.hpp"

namespace geoskel {

/// How stray points are recognised before the neighborhood graph is built. A stray point far
/// from the surface links branches that are apart on the shape and short-cuts the geodesic
/// distance across it, which moves every level set; 1 % of them is enough to wreck a tree.
struct OutlierOptions {
  /// A point is an outlier when its distance to its k-th nearest neighbour exceeds this many
  /// times the median of the same distance over those neighbours (a sparse point beside a
  /// dense surface). 0 disables the whole filter.
  double local_ratio = 3.0;
  /// ... or exceeds this many times the median over the whole cloud (stray points far from
  /// everything, which are only near each other). Generous, so that a scan whose density
  /// falls 100x with range keeps its far parts (spacing grows 10x).
  double global_ratio = 20.0;
  /// k of the test.
  int neighbor_count = 8;
};

/// True for every outlier. Deterministic and independent of the thread count.
std::vector<bool> find_outliers(const PointCloud& cloud, const OutlierOptions& options);

}  // namespace geoskel
