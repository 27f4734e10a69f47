#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

#include "geoskel/vec3.hpp"

namespace geoskel::evaluate {

/// An axis-aligned box, lo <= hi on each axis.
struct Box {
  Vec3 lo;
  Vec3 hi;
};

/// A uniform grid over boxes: every box is listed in each cell it overlaps. Only occupied cells
/// are stored (sorted, in CSR form, found through a hash table), so a thin tree spread over a
/// large bounding box costs memory in its length, not in the box's volume.
///
/// Two queries: the boxes listed in the cell of a point (enough for "is p inside some part",
/// where each part is registered by a box that contains it), and the item nearest to a point
/// under a caller's distance, found by visiting cubic shells of cells around the point until
/// the best distance is below what any unvisited cell could hold. Read-only after
/// construction, so queries may run from several threads at once.
class BoxGrid {
 public:
  /// An empty grid: every query answers nothing.
  BoxGrid() = default;

  /// boxes[i] belongs to item owners[i] (an item may own several boxes). cell_size: edge of a
  /// cubic cell, > 0; grown when the grid would span more than max_cells_per_axis cells on an
  /// axis, a box would cover more than about max_cells_per_box cells, or all boxes together
  /// more than about two million (or 8 per box, if more). Boxes with non-finite
  /// corners are left out.
  BoxGrid(const std::vector<Box>& boxes, const std::vector<std::uint32_t>& owners, double cell_size,
          std::size_t max_cells_per_axis = 4096, std::size_t max_cells_per_box = 4096);

  /// Owner ids listed in the cell that contains p (empty outside the grid), each once, in
  /// increasing order.
  std::span<const std::uint32_t> owners_near(Vec3 p) const;

  /// The owner minimizing distance_to(owner, p), with that distance; {npos, +inf} when the
  /// grid is empty. distance_to must be a true Euclidean distance from p to a set contained in
  /// the union of the owner's boxes, or the early stop is wrong. It may also take a third
  /// argument, the best distance the search holds, and answer any value that is no larger than
  /// the owner's distance and that some owner achieves: the caller may then skip the owners a
  /// cheap bound proves farther than its own best and keep the record of which owner that is
  /// (the owner returned here is only the one whose call answered the minimum).
  template <class DistanceTo>
  std::pair<std::uint32_t, double> nearest(Vec3 p, DistanceTo&& distance_to) const;

  static constexpr std::uint32_t npos = std::numeric_limits<std::uint32_t>::max();
  double cell_size() const { return cell_; }
  bool empty() const { return owners_.empty(); }

 private:
  /// (cell, box) pairs the boxes cover at the current cell size; stops counting above
  /// stop_above.
  std::size_t entry_count(const std::vector<Box>& boxes, std::size_t stop_above) const;
  static constexpr std::size_t kEntryBudget = std::size_t{1} << 21;
  std::array<long, 3> cell_of(Vec3 p) const;
  static std::uint64_t key(long x, long y, long z) {
    return (static_cast<std::uint64_t>(z) << 42) | (static_cast<std::uint64_t>(y) << 21) |
           static_cast<std::uint64_t>(x);
  }
  std::size_t slot_of(std::uint64_t k) const {
    return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ULL) >> table_shift_);
  }
  /// Owners listed in cell (x, y, z), which must lie inside the grid.
  std::span<const std::uint32_t> cell(long x, long y, long z) const;
  double lower_bound_outside_cube(Vec3 p, std::array<long, 3> center, long k) const;

  Vec3 origin_;
  double cell_ = 1.0;
  std::array<std::size_t, 3> dims_{0, 0, 0};
  std::vector<std::uint32_t> offsets_;  // occupied cells + 1 entries, into owners_
  std::vector<std::uint32_t> owners_;
  std::uint32_t owner_count_ = 0;           // largest owner id + 1
  std::vector<std::uint64_t> table_keys_;   // open addressing, linear probing; empty_key = free
  std::vector<std::uint32_t> table_cells_;  // occupied-cell index of each table slot
  int table_shift_ = 64;
  static constexpr std::uint64_t empty_key = std::numeric_limits<std::uint64_t>::max();
};

template <class DistanceTo>
std::pair<std::uint32_t, double> BoxGrid::nearest(Vec3 p, DistanceTo&& distance_to) const {
  std::uint32_t best = npos;
  double best_distance = std::numeric_limits<double>::infinity();
  if (owners_.empty() || !is_finite(p)) return {best, best_distance};
  const auto distance_of = [&](std::uint32_t owner) {
    if constexpr (std::is_invocable_v<DistanceTo&, std::uint32_t, Vec3, double>) {
      return distance_to(owner, p, best_distance);
    } else {
      return distance_to(owner, p);
    }
  };
  const auto center = cell_of(p);
  // Shells closer than the grid itself are empty: start at the Chebyshev distance to it.
  long first = 0;
  long last = 0;
  for (int a = 0; a < 3; ++a) {
    const long n = static_cast<long>(dims_[static_cast<std::size_t>(a)]);
    const long c = center[static_cast<std::size_t>(a)];
    first = std::max(first, std::max(-c, c - (n - 1)));
    last = std::max(last, std::max(c, n - 1 - c));
  }
  // A query far from every occupied cell (a stray skeleton node in an empty corner of the
  // grid) would visit ever larger empty shells: once the cells looked at outnumber the owners,
  // a scan over every owner is cheaper and exact.
  std::size_t budget = 4 * static_cast<std::size_t>(owner_count_) + 64;
  auto scan_all = [&] {
    for (std::uint32_t owner = 0; owner < owner_count_; ++owner) {
      const double d = distance_of(owner);
      if (d < best_distance || (d == best_distance && owner < best)) {
        best_distance = d;
        best = owner;
      }
    }
    return std::pair<std::uint32_t, double>{best, best_distance};
  };
  for (long k = first; k <= last; ++k) {
    const long z0 = std::max(0L, center[2] - k);
    const long z1 = std::min(static_cast<long>(dims_[2]) - 1, center[2] + k);
    const long y0 = std::max(0L, center[1] - k);
    const long y1 = std::min(static_cast<long>(dims_[1]) - 1, center[1] + k);
    const long x0 = std::max(0L, center[0] - k);
    const long x1 = std::min(static_cast<long>(dims_[0]) - 1, center[0] + k);
    for (long z = z0; z <= z1; ++z) {
      for (long y = y0; y <= y1; ++y) {
        const bool on_shell_yz = std::abs(z - center[2]) == k || std::abs(y - center[1]) == k;
        // Inside the shell's yz cross-section only the two x faces belong to the shell.
        const long step = on_shell_yz ? 1 : std::max(1L, 2 * k);
        for (long x = on_shell_yz ? x0 : center[0] - k; x <= x1; x += step) {
          if (x < x0) continue;
          if (budget-- == 0) return scan_all();
          for (const std::uint32_t owner : cell(x, y, z)) {
            const double d = distance_of(owner);
            if (d < best_distance || (d == best_distance && owner < best)) {
              best_distance = d;
              best = owner;
            }
          }
        }
      }
    }
    if (best_distance <= lower_bound_outside_cube(p, center, k)) break;
  }
  return {best, best_distance};
}

}  // namespace geoskel::evaluate
