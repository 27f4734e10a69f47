// Crossings on edges that share a graph vertex are one section: the level set's connectivity
// read off the neighborhood graph, with no distance threshold at all.

#include <algorithm>
#include <utility>

#include "detail/union_find.hpp"
#include "sections/level_partition.hpp"

namespace geoskel::detail {

std::vector<std::uint32_t> partition_by_shared_vertex(std::span<const Crossing> crossings,
                                                      std::uint32_t& count) {
  const std::size_t n = crossings.size();
  UnionFind sets(n);
  // Crossings come sorted by lower endpoint: runs with the same one are joined in one pass.
  for (std::size_t i = 1; i < n; ++i) {
    if (crossings[i].lower == crossings[i - 1].lower) {
      sets.unite(static_cast<std::uint32_t>(i - 1), static_cast<std::uint32_t>(i));
    }
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_upper(n);
  for (std::size_t i = 0; i < n; ++i)
    by_upper[i] = {crossings[i].upper, static_cast<std::uint32_t>(i)};
  std::sort(by_upper.begin(), by_upper.end());
  for (std::size_t i = 1; i < n; ++i) {
    if (by_upper[i].first == by_upper[i - 1].first)
      sets.unite(by_upper[i - 1].second, by_upper[i].second);
  }
  return sets.labels(count);
}

}  // namespace geoskel::detail
