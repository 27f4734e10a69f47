#include "support/centerline_metrics.hpp"

#include <stdexcept>

namespace geoskel::test {

Skeleton to_skeleton(const Centerline& centerline) {
  Skeleton skeleton;
  skeleton.nodes.reserve(centerline.nodes.size());
  for (const auto& node : centerline.nodes) {
    SkeletonNode n;
    n.position = node.position;
    n.radius = node.radius;
    n.parent = node.parent;
    skeleton.nodes.push_back(n);
  }
  return skeleton;
}

SkeletonScore score_skeleton(const Skeleton& skeleton, const Centerline& truth) {
  if (truth.nodes.empty()) throw std::invalid_argument("score_skeleton: empty truth");
  for (const auto& node : truth.nodes) {
    if (!(node.radius > 0.0)) {
      throw std::invalid_argument("score_skeleton: truth radii must be positive");
    }
  }
  return geoskel::score_skeleton(skeleton, to_skeleton(truth));
}

}  // namespace geoskel::test
