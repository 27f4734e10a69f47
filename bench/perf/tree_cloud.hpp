#pragma once

// The input of the speed benchmarks: a synthetic branching tree sampled on its surface, and a
// binary PLY writer for it (the format a user feeds the command line).

#include <cstddef>
#include <cstdint>
#include <string>

#include "geoskel/point_cloud.hpp"

namespace geoskel::bench {

/// Scalar type of the x, y, z properties of a written PLY.
enum class PlyScalar { kFloat32, kFloat64 };

/// The random tree of the test suite (depth 4, tree seed 1), its surface sampled uniformly
/// with exactly `point_count` points from `seed`. Deterministic.
PointCloud make_tree_cloud(std::size_t point_count, std::uint64_t seed = 1);

/// The same tree as a planar scan: points only on planes normal to y, ten times closer within
/// a plane than between planes (CT contours), `point_count` of them. Deterministic.
PointCloud make_planar_tree_cloud(std::size_t point_count, std::uint64_t seed = 1);

/// Writes the tree's true centerline (the skeleton both clouds are sampled around) as SWC.
void write_tree_truth(const std::string& path);

/// Writes the points as a binary little-endian PLY with one vertex element (x, y, z of type
/// `scalar`). Returns the file size in bytes. Throws std::runtime_error on I/O failure.
std::uint64_t write_binary_ply(const PointCloud& cloud, const std::string& path, PlyScalar scalar);

}  // namespace geoskel::bench
