#pragma once

#include "geoskel/params.hpp"
#include "geoskel/point_cloud.hpp"
#include "geoskel/result.hpp"
#include "geoskel/run_options.hpp"

namespace geoskel {

/// Extracts the skeletal curves of a point cloud (Verroust & Lazarus 1999), running the stages
/// in order: neighborhood graph, source, geodesic field, level sets, sections, linking,
/// refinement, point labels. Every connected component of the neighborhood graph gets its own
/// tree. Throws Error(kBadParams) for invalid parameters and Error(kBadGeometry) for clouds
/// that cannot be skeletonized (fewer than n + 1 points, non-finite or all-identical points).
Result extract_skeleton(const PointCloud& cloud, const Params& params = {});

/// The same, reporting progress through `run` (see run_options.hpp); the result is identical.
Result extract_skeleton(const PointCloud& cloud, const Params& params, const RunOptions& run);

}  // namespace geoskel
