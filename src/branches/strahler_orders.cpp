// Strahler orders of the branches, from the tips down.

#include "geoskel/branches.hpp"

namespace geoskel {

std::vector<std::uint32_t> strahler_orders(const std::vector<Branch>& branches) {
  std::vector<std::uint32_t> order(branches.size(), 1);
  std::vector<std::uint32_t> largest(branches.size(), 0);  // largest child order so far
  std::vector<std::uint32_t> ties(branches.size(), 0);     // children with that order
  // Children come after their parent, so a backward sweep finishes every child first.
  for (std::size_t b = branches.size(); b-- > 0;) {
    if (largest[b] > 0) order[b] = ties[b] >= 2 ? largest[b] + 1 : largest[b];
    const std::int32_t parent = branches[b].parent;
    if (parent < 0) continue;
    const auto p = static_cast<std::size_t>(parent);
    if (order[b] > largest[p]) {
      largest[p] = order[b];
      ties[p] = 1;
    } else if (order[b] == largest[p]) {
      ++ties[p];
    }
  }
  return order;
}

}  // namespace geoskel
