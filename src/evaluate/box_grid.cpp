#include "evaluate/box_grid.hpp"

#include <bit>
#include <utility>

namespace geoskel::evaluate {
namespace {

double coordinate(Vec3 v, int axis) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); }

bool is_finite_box(const Box& box) { return is_finite(box.lo) && is_finite(box.hi); }

double largest_box_edge(const std::vector<Box>& boxes) {
  double largest = 0.0;
  for (const Box& box : boxes) {
    if (!is_finite_box(box)) continue;
    for (int a = 0; a < 3; ++a) {
      largest = std::max(largest, coordinate(box.hi, a) - coordinate(box.lo, a));
    }
  }
  return largest;
}

}  // namespace

std::size_t BoxGrid::entry_count(const std::vector<Box>& boxes, std::size_t stop_above) const {
  std::size_t total = 0;
  for (const Box& box : boxes) {
    if (!is_finite_box(box)) continue;
    const auto a = cell_of(box.lo);
    const auto b = cell_of(box.hi);
    total += static_cast<std::size_t>((b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1));
    if (total > stop_above) break;
  }
  return total;
}

BoxGrid::BoxGrid(const std::vector<Box>& boxes, const std::vector<std::uint32_t>& owners,
                 double cell_size, std::size_t max_cells_per_axis, std::size_t max_cells_per_box) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf};
  Vec3 hi{-inf, -inf, -inf};
  for (const Box& box : boxes) {
    if (!is_finite_box(box)) continue;
    lo = {std::min(lo.x, box.lo.x), std::min(lo.y, box.lo.y), std::min(lo.z, box.lo.z)};
    hi = {std::max(hi.x, box.hi.x), std::max(hi.y, box.hi.y), std::max(hi.z, box.hi.z)};
  }
  if (!(lo.x <= hi.x)) return;  // no finite box: an empty grid that answers nothing
  origin_ = lo;
  cell_ = cell_size > 0.0 && std::isfinite(cell_size) ? cell_size : 1.0;
  // A box may span at most ~cbrt(max_cells_per_box) cells per axis.
  const double box_edge_cells = std::cbrt(static_cast<double>(max_cells_per_box)) - 1.0;
  cell_ = std::max(cell_, largest_box_edge(boxes) / std::max(1.0, box_edge_cells));
  // Coarser cells also when all boxes together would list more (cell, box) pairs than a
  // fixed budget: many long, thin parts spread over a large box (a skeleton of noise) would
  // otherwise fill and sort tens of millions of pairs for a handful of queries.
  const std::size_t max_entries = std::max<std::size_t>(kEntryBudget, 8 * boxes.size());
  for (;;) {
    bool fits = true;
    for (int a = 0; a < 3; ++a) {
      const double extent = coordinate(hi, a) - coordinate(lo, a);
      dims_[static_cast<std::size_t>(a)] = static_cast<std::size_t>(std::floor(extent / cell_)) + 1;
      fits = fits && dims_[static_cast<std::size_t>(a)] <= max_cells_per_axis;
    }
    if (fits && entry_count(boxes, max_entries) <= max_entries) break;
    cell_ *= 1.5;
  }

  // Every (cell, owner) pair, sorted by cell then owner: deterministic CSR of occupied cells.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
  entries.reserve(entry_count(boxes, max_entries));
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (!is_finite_box(boxes[i])) continue;
    const auto a = cell_of(boxes[i].lo);
    const auto b = cell_of(boxes[i].hi);
    for (long z = a[2]; z <= b[2]; ++z)
      for (long y = a[1]; y <= b[1]; ++y)
        for (long x = a[0]; x <= b[0]; ++x) entries.emplace_back(key(x, y, z), owners[i]);
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());

  std::vector<std::uint64_t> cell_keys;
  owners_.reserve(entries.size());
  for (const auto& [k, owner] : entries) {
    if (cell_keys.empty() || cell_keys.back() != k) {
      cell_keys.push_back(k);
      offsets_.push_back(static_cast<std::uint32_t>(owners_.size()));
    }
    owners_.push_back(owner);
    owner_count_ = std::max(owner_count_, owner + 1);
  }
  offsets_.push_back(static_cast<std::uint32_t>(owners_.size()));

  // Hash table at most half full.
  const std::size_t table_size = std::bit_ceil(std::max<std::size_t>(2 * cell_keys.size(), 2));
  table_shift_ = 64 - std::countr_zero(table_size);
  table_keys_.assign(table_size, empty_key);
  table_cells_.assign(table_size, 0);
  for (std::size_t c = 0; c < cell_keys.size(); ++c) {
    std::size_t slot = slot_of(cell_keys[c]);
    while (table_keys_[slot] != empty_key) slot = (slot + 1) & (table_size - 1);
    table_keys_[slot] = cell_keys[c];
    table_cells_[slot] = static_cast<std::uint32_t>(c);
  }
}

std::span<const std::uint32_t> BoxGrid::cell(long x, long y, long z) const {
  const std::uint64_t k = key(x, y, z);
  const std::size_t mask = table_keys_.size() - 1;
  for (std::size_t slot = slot_of(k);; slot = (slot + 1) & mask) {
    if (table_keys_[slot] == empty_key) return {};
    if (table_keys_[slot] == k) {
      const std::uint32_t c = table_cells_[slot];
      return {owners_.data() + offsets_[c], owners_.data() + offsets_[c + 1]};
    }
  }
}

std::array<long, 3> BoxGrid::cell_of(Vec3 p) const {
  // Unclamped for points outside the grid (nearest() needs the true shell geometry), but kept
  // in a range where the conversion to long is defined.
  std::array<long, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double relative = (coordinate(p, a) - coordinate(origin_, a)) / cell_;
    c[static_cast<std::size_t>(a)] =
        static_cast<long>(std::floor(std::clamp(relative, -1e15, 1e15)));
  }
  return c;
}

std::span<const std::uint32_t> BoxGrid::owners_near(Vec3 p) const {
  if (owners_.empty() || !is_finite(p)) return {};
  const auto c = cell_of(p);
  for (std::size_t a = 0; a < 3; ++a) {
    if (c[a] < 0 || c[a] >= static_cast<long>(dims_[a])) return {};
  }
  return cell(c[0], c[1], c[2]);
}

double BoxGrid::lower_bound_outside_cube(Vec3 p, std::array<long, 3> center, long k) const {
  double bound = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const auto axis = static_cast<std::size_t>(a);
    const double lo = coordinate(origin_, a) + static_cast<double>(center[axis] - k) * cell_;
    const double hi = coordinate(origin_, a) + static_cast<double>(center[axis] + k + 1) * cell_;
    bound = std::min(bound, std::min(coordinate(p, a) - lo, hi - coordinate(p, a)));
  }
  return std::max(bound, 0.0);
}

}  // namespace geoskel::evaluate
