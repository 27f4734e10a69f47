// Paper §4, literally: the graph N(S_i, 2) linking every crossing to its two nearest ones,
// with edges longer than w_i = cut_factor * median(second-neighbour distance) cut.

#include <cmath>

#include "detail/median.hpp"
#include "detail/point_kd_tree.hpp"
#include "detail/union_find.hpp"
#include "sections/level_partition.hpp"

namespace geoskel::detail {

std::vector<std::uint32_t> partition_by_paper_rule(std::span<const Vec3> positions,
                                                   double cut_factor, std::uint32_t& count) {
  const std::size_t n = positions.size();
  UnionFind sets(n);
  if (n >= 2) {
    const PointKdTree tree(positions);
    // Row i: the two nearest other crossings of i and their squared distances.
    std::vector<std::uint32_t> nearest(2 * n, 0);
    std::vector<double> nearest_d2(2 * n, 0.0);
    std::vector<double> second_distance(n, 0.0);
    std::uint32_t found[3];
    float d2[3];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t got = tree.nearest(positions[i], 3, found, d2);
      std::size_t written = 0;
      for (std::size_t j = 0; j < got && written < 2; ++j) {
        if (found[j] == i) continue;
        nearest[2 * i + written] = found[j];
        nearest_d2[2 * i + written] = d2[j];
        ++written;
      }
      for (; written < 2; ++written) {  // a level with two crossings: repeat the only one
        nearest[2 * i + written] = nearest[2 * i];
        nearest_d2[2 * i + written] = nearest_d2[2 * i];
      }
      second_distance[i] = std::sqrt(nearest_d2[2 * i + 1]);
    }
    std::vector<double> scratch = second_distance;
    const double w = cut_factor * median_in_place(scratch);
    for (std::size_t i = 0; i < 2 * n; ++i) {
      if (std::sqrt(nearest_d2[i]) <= w) sets.unite(static_cast<std::uint32_t>(i / 2), nearest[i]);
    }
  }
  return sets.labels(count);
}

}  // namespace geoskel::detail
