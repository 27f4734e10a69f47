// The default split of a level set: crossings within cut_factor sampling distances of each
// other are one section. The sampling distance is read off the neighborhood graph (the length
// of the edge a crossing lies on), which adapts to uneven density and, unlike the paper's
// median second-neighbour distance, does not shrink to the width of the bunches that the
// crossings of one vertex's edges form beside it.

#include "detail/point_kd_tree.hpp"
#include "detail/union_find.hpp"
#include "sections/level_partition.hpp"

namespace geoskel::detail {

std::vector<std::uint32_t> partition_by_edge_radius(std::span<const Vec3> positions,
                                                    std::span<const Crossing> crossings,
                                                    double cut_factor, std::uint32_t& count) {
  const std::size_t n = positions.size();
  UnionFind sets(n);
  if (n >= 2) {
    const PointKdTree tree(positions);
    std::vector<std::pair<std::uint32_t, float>> found;
    for (std::size_t i = 0; i < n; ++i) {
      const double radius = cut_factor * static_cast<double>(crossings[i].edge_length);
      tree.within(positions[i], radius, found);
      for (const auto& hit : found) sets.unite(static_cast<std::uint32_t>(i), hit.first);
    }
  }
  return sets.labels(count);
}

}  // namespace geoskel::detail
