#pragma once

// An octree read off the Morton order of the points: every cell is a run of the sorted
// points, so building it takes a few binary searches per cell and moves no point. It is the
// index that find_nearest_neighbors walks one leaf of points at a time.

#include <cstdint>
#include <span>
#include <vector>

#include "geoskel/default_init_allocator.hpp"
#include "geoskel/vec3.hpp"

namespace geoskel::detail {

/// Points per leaf for neighbour queries: enough to share a walk of the tree, few enough that
/// a leaf's box stays near the size of one point's neighbourhood.
inline constexpr std::size_t kNeighborLeafSize = 48;

/// Axis-aligned box in the octree's float coordinates.
struct FloatBox {
  float low[3];
  float high[3];
};

struct MortonOctree {
  struct Node {
    FloatBox box{};                 ///< bounding box of the node's points (not of its cell)
    std::uint32_t begin = 0;        ///< first sorted slot of its points
    std::uint32_t end = 0;          ///< one past the last
    std::uint32_t first_child = 0;  ///< children are nodes[first_child, first_child + count)
    std::uint32_t child_count = 0;  ///< 0 for a leaf
  };

  std::vector<std::uint32_t> order;  ///< input index of each sorted slot
  /// Coordinates of each sorted slot, centred on the bounding box: floats halve the memory
  /// traffic, and centring keeps their precision relative to the cloud's extent even for
  /// georeferenced coordinates. Not zero-filled on resize: the threads that write them touch
  /// their pages first.
  DefaultInitVector<float> x, y, z;
  std::vector<Node> nodes;  ///< nodes[0] is the root; a child's index exceeds its parent's
  std::vector<std::uint32_t> leaves;  ///< indices of the leaf nodes, in Morton order

  std::size_t size() const { return order.size(); }
};

/// Cells are split until they hold at most leaf_size points (or are one Morton cell wide:
/// duplicates stay together).
MortonOctree build_morton_octree(std::span<const Vec3> points, std::size_t leaf_size);

/// Squared distance from (px, py, pz) to the box, 0 inside. Computed term by term like a
/// point-to-point squared distance, so in float it never exceeds the squared distance to
/// any point in the box: pruning by it loses no neighbour.
inline float squared_distance(const FloatBox& box, float px, float py, float pz) {
  auto gap = [](float value, float low, float high) {
    return value < low ? low - value : (value > high ? value - high : 0.0F);
  };
  const float dx = gap(px, box.low[0], box.high[0]);
  const float dy = gap(py, box.low[1], box.high[1]);
  const float dz = gap(pz, box.low[2], box.high[2]);
  return dx * dx + dy * dy + dz * dz;
}

/// Squared distance between two boxes, 0 where they overlap; never more than the squared
/// distance between a point of one and a point of the other.
inline float squared_distance(const FloatBox& a, const FloatBox& b) {
  float sum = 0.0F;
  for (int axis = 0; axis < 3; ++axis) {
    const float gap = a.low[axis] > b.high[axis]   ? a.low[axis] - b.high[axis]
                      : b.low[axis] > a.high[axis] ? b.low[axis] - a.high[axis]
                                                   : 0.0F;
    sum += gap * gap;
  }
  return sum;
}

}  // namespace geoskel::detail
