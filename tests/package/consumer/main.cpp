// Extracts the skeleton of a small generated cylinder through the installed headers and
// library only; exits 0 when it has nodes along the axis.

#include <cmath>
#include <cstdio>
#include <geoskel/geoskel.hpp>
#include <numbers>
#include <random>

int main() {
  // Radius 1, length 8, along z: 3,000 points uniform on the side.
  std::mt19937 random(1);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), height(0.0, 8.0);
  geoskel::PointCloud cloud;
  for (int i = 0; i < 3000; ++i) {
    const double a = angle(random);
    cloud.points.push_back({std::cos(a), std::sin(a), height(random)});
  }
  const geoskel::Result result = geoskel::extract_skeleton(cloud);
  double farthest_from_axis = 0.0;
  for (const geoskel::SkeletonNode& node : result.skeleton.nodes) {
    farthest_from_axis =
        std::fmax(farthest_from_axis, std::hypot(node.position.x, node.position.y));
  }
  std::printf("geoskel %s: %zu nodes, %zu branch nodes, farthest %.3f from the axis\n",
              geoskel::kVersion, result.skeleton.size(),
              geoskel::count_branch_nodes(result.skeleton), farthest_from_axis);
  return result.skeleton.size() > 0 && farthest_from_axis < 0.5 ? 0 : 1;
}
