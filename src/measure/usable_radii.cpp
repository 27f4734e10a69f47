#include "measure/usable_radii.hpp"

#include <cmath>
#include <string>

#include "detail/median.hpp"
#include "geoskel/error.hpp"

namespace geoskel::detail {
namespace {

bool usable(double radius) { return radius > 0.0 && std::isfinite(radius); }

}  // namespace

std::vector<double> usable_radii(const Skeleton& skeleton, const char* who) {
  std::vector<double> known;
  for (const SkeletonNode& node : skeleton.nodes) {
    if (!is_finite(node.position)) {
      throw Error(ErrorKind::kBadGeometry,
                  std::string(who) + ": the skeleton has a non-finite node position");
    }
    if (usable(node.radius)) known.push_back(node.radius);
  }
  if (skeleton.empty()) return {};
  if (known.empty()) {
    throw Error(ErrorKind::kBadGeometry,
                std::string(who) + ": the skeleton has no node with a positive radius");
  }
  const double fallback = median_in_place(known);
  std::vector<double> radii;
  radii.reserve(skeleton.size());
  for (const SkeletonNode& node : skeleton.nodes) {
    radii.push_back(usable(node.radius) ? node.radius : fallback);
  }
  return radii;
}

}  // namespace geoskel::detail
