#include "neighborhood/join_components.hpp"

#include <algorithm>
#include <cstdint>
#include <tuple>

#include "detail/union_find.hpp"

namespace geoskel::detail {
namespace {

struct Candidate {
  float length = 0.0F;
  std::uint32_t a = 0;  // a < b
  std::uint32_t b = 0;
};

/// Per point with a neighbour in another component, the edge to the nearest such neighbour.
std::vector<Candidate> candidates(const PointCloud& cloud, const NearestNeighborLists& lists,
                                  const std::vector<std::uint32_t>& label) {
  std::vector<Candidate> out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const std::uint32_t* row = lists.indices.data() + i * lists.row_length;
    const std::uint32_t* other = std::find_if(
        row, row + lists.row_length, [&](std::uint32_t j) { return label[j] != label[i]; });
    if (other == row + lists.row_length) continue;
    const auto self = static_cast<std::uint32_t>(i);
    out.push_back({static_cast<float>(distance(cloud.points[i], cloud.points[*other])),
                   std::min(self, *other), std::max(self, *other)});
  }
  return out;
}

}  // namespace

std::vector<Edge> join_components(const PointCloud& cloud, const NearestNeighborLists& lists,
                                  const GraphComponents& components) {
  std::vector<Candidate> found = candidates(cloud, lists, components.label);
  std::sort(found.begin(), found.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.length, x.a, x.b) < std::tie(y.length, y.a, y.b);
  });
  UnionFind joined(components.count());
  std::vector<Edge> edges;
  for (const Candidate& c : found) {
    if (joined.unite(components.label[c.a], components.label[c.b])) edges.emplace_back(c.a, c.b);
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

}  // namespace geoskel::detail
