#pragma once

// A planar scan (CT or MRI contours, a stack of cross-sections) recognised as such: every point
// lies on one of a few parallel planes, and the planes lie farther apart than the points along
// a plane. The n nearest neighbours then stay on their own plane, and the geodesics of the
// paper's graph cannot cross from one contour to the next except where the graph happens to
// reach. Knowing the stack, every point is joined to its nearest point on the planes either
// side (find_slice_bridges).

#include <cstdint>
#include <optional>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "neighborhood/bridge_edges.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel::detail {

inline constexpr std::uint32_t kNoSlice = 0xFFFFFFFFu;

/// The planes of a planar scan, lowest first along `normal`.
struct SliceStack {
  Vec3 normal{0, 0, 1};                 ///< unit vector across the planes
  std::vector<double> heights;          ///< per slice, the mean of dot(point, normal)
  std::vector<std::uint32_t> offsets;   ///< CSR: slice s holds members[offsets[s]..offsets[s+1])
  std::vector<std::uint32_t> members;   ///< point indices, ascending within each slice
  std::vector<std::uint32_t> slice_of;  ///< per point, its slice, or kNoSlice (a stray point)
  double spacing = 0.0;                 ///< median distance between neighbouring planes
  double in_plane_spacing = 0.0;        ///< median nearest-neighbour distance

  std::size_t slice_count() const { return heights.size(); }
};

/// The slice stack of the cloud, found from the nearest neighbours in `lists` (row length at
/// least 1), or nothing when the cloud is not one: fewer than three planes, planes not parallel,
/// points off them, or planes no farther apart than twice the in-plane spacing (the plain n
/// nearest reach across those).
std::optional<SliceStack> find_slice_stack(const PointCloud& cloud,
                                           const NearestNeighborLists& lists);

/// The bridges of a stack: between neighbouring planes, and across a plane where a contour is
/// the last on one side.
struct SliceBridges {
  std::vector<Edge> between_planes;
  std::vector<Edge> within_planes;
};

/// For every point of the stack, an edge to its nearest point on each neighbouring plane
/// (planes at most 2.5 spacings apart), kept where that point looks back to the start's
/// contour (its nearest point on the start's plane lies near the start, or along the plane
/// within two edge lengths of it) and the edge is at most twice the start's other one; else
/// the far end lies on another part of the shape (a twig beside the start's, a branch its tube
/// ends against). A point left with a bridge on one side only also gets one across its own
/// plane (see SliceBridges). `lists` gives the in-plane edges of that look-back and the
/// contours' directions. Sorted pairs (i < j), sorted and without repeats, the same whatever
/// the thread count.
SliceBridges find_slice_bridges(const PointCloud& cloud, const NearestNeighborLists& lists,
                                const SliceStack& stack);

}  // namespace geoskel::detail
