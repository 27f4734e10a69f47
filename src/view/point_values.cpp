// The values a picture colours points by: from an extraction run's labels, or, for a skeleton
// saved without labels, from each point's nearest skeleton node.
#include <cstdint>
#include <string>
#include <vector>

#include "detail/point_kd_tree.hpp"
#include "geoskel/error.hpp"
#include "geoskel/view.hpp"

namespace geoskel {
namespace {

/// Length along the skeleton from each node's root, and the number of edges from it.
/// Parents come before their children, so one pass in index order suffices.
void measure_from_roots(const Skeleton& skeleton, std::vector<double>& length,
                        std::vector<std::int32_t>& depth) {
  const std::size_t n = skeleton.size();
  length.assign(n, 0.0);
  depth.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    if (parent < 0) continue;
    if (static_cast<std::size_t>(parent) >= i)
      throw Error(ErrorKind::kBadParams, "skeleton node " + std::to_string(i) +
                                             " comes before its parent " + std::to_string(parent));
    const auto p = static_cast<std::size_t>(parent);
    length[i] = length[p] + distance(skeleton.nodes[p].position, skeleton.nodes[i].position);
    depth[i] = depth[p] + 1;
  }
}

bool has_levels(const Skeleton& skeleton) {
  for (const SkeletonNode& node : skeleton.nodes)
    if (node.level >= 0) return true;
  return false;
}

}  // namespace

PointValues point_values_from_labels(const PointLabels& labels) {
  PointValues values;
  values.distance = labels.distance;
  values.level = labels.level;
  values.node = labels.node;
  return values;
}

PointValues point_values_from_skeleton(const PointCloud& cloud, const Skeleton& skeleton) {
  PointValues values;
  values.distance.assign(cloud.size(), -1.0);
  values.level.assign(cloud.size(), -1);
  values.node.assign(cloud.size(), -1);
  values.distance_name = "distance along the skeleton (nearest node)";
  values.level_name = has_levels(skeleton) ? "level (nearest node)" : "edges from the root";
  if (skeleton.empty()) return values;

  std::vector<double> length;
  std::vector<std::int32_t> depth;
  measure_from_roots(skeleton, length, depth);
  std::vector<Vec3> node_positions;
  node_positions.reserve(skeleton.size());
  for (const SkeletonNode& node : skeleton.nodes) node_positions.push_back(node.position);
  const detail::PointKdTree tree(node_positions);
  const bool levels = has_levels(skeleton);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::uint32_t nearest = 0;
    float squared = 0.0f;
    tree.nearest(cloud.points[i], 1, &nearest, &squared);
    values.node[i] = static_cast<std::int32_t>(nearest);
    values.distance[i] = length[nearest];
    values.level[i] = levels ? skeleton.nodes[nearest].level : depth[nearest];
  }
  return values;
}

}  // namespace geoskel
