#pragma once

// Voxel downsampling before extraction (the command line's --voxel): one point per occupied
// cube of a grid, so that a cloud too large for memory, or sampled far more densely than its
// tubes need, becomes one the method can run on, while every input point still finds its node.

#include <cstdint>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "geoskel/result.hpp"

namespace geoskel {

/// A downsampled cloud and the map between it and its input.
struct VoxelSample {
  PointCloud cloud;                      ///< the kept points, in input order
  std::vector<std::uint32_t> kept;       ///< input index of each kept point
  std::vector<std::uint32_t> sample_of;  ///< for each input point, its voxel's kept point
};

/// Keeps, of every occupied voxel (cubes of edge `voxel_size`, cloud units, aligned on the
/// cloud's minimum corner), the input point nearest to the centroid of the voxel's points:
/// an input point, not the centroid, so that the kept points lie on the sampled surface.
/// Ties go to the lexicographically smallest (x, y, z), then (exact duplicates) to the lowest
/// input index. Serial and exact: the same input gives the same sample on any thread count,
/// and the same kept positions in any input order. Throws Error(kBadParams) when
/// voxel_size is not a positive finite number or so small that the grid would exceed 2^62
/// cells along an axis.
VoxelSample voxel_downsample(const PointCloud& cloud, double voxel_size);

/// Labels of the sample turned into labels of the input: every input point takes those of
/// its voxel's kept point (`sample.sample_of`).
PointLabels labels_for_input(const PointLabels& sample_labels, const VoxelSample& sample);

}  // namespace geoskel
