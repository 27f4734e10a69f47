// Sample skeletons and results for the writer tests.
#pragma once

#include "geoskel/result.hpp"
#include "geoskel/skeleton.hpp"
#include "read/skeleton_test_util.hpp"

namespace geoskel::test {

/// Three nodes in a chain, with values that need every digit to round-trip.
inline Skeleton chain_skeleton() {
  Skeleton skeleton;
  skeleton.nodes.resize(3);
  skeleton.nodes[0].position = {0, 0, 0};
  skeleton.nodes[0].radius = 1;
  skeleton.nodes[0].level = 0;
  skeleton.nodes[1].position = {1, 0.5, -2};
  skeleton.nodes[1].radius = 0.25;
  skeleton.nodes[1].parent = 0;
  skeleton.nodes[1].level = 1;
  skeleton.nodes[2].position = {1.5, 1e-7, 3};
  skeleton.nodes[2].radius = 0.1;
  skeleton.nodes[2].parent = 1;
  skeleton.nodes[2].level = 2;
  return skeleton;
}

/// A forest of two trees, one with a branch, coordinates with long decimal expansions.
inline Skeleton forest_skeleton() {
  Skeleton skeleton;
  const double third = 1.0 / 3.0;
  const std::vector<std::pair<Vec3, std::int32_t>> nodes = {
      {{0.1, 0.2, 0.3}, -1},    {{third, 2 * third, 1e-300}, 0},
      {{-1e300, 5e-324, 7}, 1}, {{3.141592653589793, 2.718281828459045, -0.0}, 1},
      {{10, 10, 10}, -1},       {{11, 10, 10}, 4}};
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    SkeletonNode node;
    node.position = nodes[i].first;
    node.parent = nodes[i].second;
    node.radius = 0.01 * static_cast<double>(i) + third;
    node.level = static_cast<std::int32_t>(i);
    node.component = i < 4 ? 0 : 1;
    skeleton.nodes.push_back(node);
  }
  return skeleton;
}

inline Result sample_result() {
  Result result;
  result.skeleton = chain_skeleton();
  result.params.neighbor_count = 8;
  result.params.min_neighbor_count = 6;
  result.params.max_neighbor_count = 20;
  result.params.level_count = 40;
  result.params.alpha = 0.05;
  result.params.beta = 0.9;
  result.params.source = parse_source("lowest-z");
  result.params.section_rule = parse_section_rule("paper");
  result.params.cut_factor = 1.25;
  result.params.spur_length = 3;
  result.params.threads = 2;
  result.components.push_back({1000, 17, 12.5, 40, 3});
  result.mean_edge_length = 0.3125;
  return result;
}

}  // namespace geoskel::test
