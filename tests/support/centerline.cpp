#include "support/centerline.hpp"

#include <algorithm>

namespace geoskel::test {

std::vector<std::size_t> centerline_degrees(const Centerline& centerline) {
  std::vector<std::size_t> degrees(centerline.nodes.size(), 0);
  for (std::size_t i = 0; i < centerline.nodes.size(); ++i) {
    const int parent = centerline.nodes[i].parent;
    if (parent >= 0) {
      ++degrees[i];
      ++degrees[static_cast<std::size_t>(parent)];
    }
  }
  return degrees;
}

std::size_t truth_branch_node_count(const Centerline& centerline) {
  const auto degrees = centerline_degrees(centerline);
  return static_cast<std::size_t>(
      std::count_if(degrees.begin(), degrees.end(), [](std::size_t d) { return d >= 3; }));
}

std::size_t truth_endpoint_count(const Centerline& centerline) {
  const auto degrees = centerline_degrees(centerline);
  return static_cast<std::size_t>(std::count(degrees.begin(), degrees.end(), std::size_t{1}));
}

double centerline_length(const Centerline& centerline) {
  double length = 0.0;
  for (const auto& node : centerline.nodes) {
    if (node.parent >= 0) {
      length +=
          distance(node.position, centerline.nodes[static_cast<std::size_t>(node.parent)].position);
    }
  }
  return length;
}

}  // namespace geoskel::test
