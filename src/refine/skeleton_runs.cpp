#include "refine/skeleton_runs.hpp"

#include "detail/median.hpp"

namespace geoskel::detail {

std::vector<std::size_t> child_run(const Skeleton& skeleton, const SkeletonChildren& kids,
                                   std::size_t branch, std::size_t first, double max_length) {
  std::vector<std::size_t> run;
  double length = 0.0;
  std::size_t previous = branch;
  std::size_t at = first;
  for (;;) {
    length += distance(skeleton.nodes[previous].position, skeleton.nodes[at].position);
    if (length > max_length) break;
    run.push_back(at);
    if (kids.count(at) != 1) break;
    previous = at;
    at = kids.of(at)[0];
  }
  return run;
}

std::vector<std::size_t> end_run(const Skeleton& skeleton, const SkeletonChildren& kids,
                                 std::size_t tip, double max_length) {
  const bool upward = kids.count(tip) == 0;
  std::vector<std::size_t> run{tip};
  double length = 0.0;
  for (std::size_t at = tip;;) {
    std::size_t next = 0;
    if (upward) {
      if (skeleton.nodes[at].parent < 0) break;
      next = static_cast<std::size_t>(skeleton.nodes[at].parent);
    } else {
      if (kids.count(at) != 1) break;
      next = kids.of(at)[0];
    }
    if (kids.count(next) != 1) break;  // a branch node (or, downward, a tip) ends the run
    length += distance(skeleton.nodes[at].position, skeleton.nodes[next].position);
    if (length > max_length) break;
    run.push_back(next);
    at = next;
  }
  return run;
}

void parent_run(const Skeleton& skeleton, const SkeletonChildren& kids, std::size_t branch,
                std::vector<std::size_t>& nodes, std::vector<double>& arc) {
  nodes.clear();
  arc.clear();
  double length = 0.0;
  std::size_t at = branch;
  while (skeleton.nodes[at].parent >= 0) {
    const auto up = static_cast<std::size_t>(skeleton.nodes[at].parent);
    length += distance(skeleton.nodes[at].position, skeleton.nodes[up].position);
    nodes.push_back(up);
    arc.push_back(length);
    if (kids.count(up) != 1) break;
    at = up;
  }
}

LeafBranch leaf_branch(const Skeleton& skeleton, const SkeletonChildren& kids, std::size_t tip) {
  LeafBranch leaf;
  std::size_t at = tip;
  for (;;) {
    leaf.chain.push_back(at);
    const std::int32_t parent = skeleton.nodes[at].parent;
    if (parent < 0) return {};
    const auto up = static_cast<std::size_t>(parent);
    leaf.length += distance(skeleton.nodes[at].position, skeleton.nodes[up].position);
    if (kids.count(up) >= 2) {
      leaf.branch_node = up;
      return leaf;
    }
    at = up;
  }
}

double median_radius(const Skeleton& skeleton, const std::vector<std::size_t>& nodes) {
  std::vector<double> r;
  r.reserve(nodes.size());
  for (std::size_t i : nodes) r.push_back(skeleton.nodes[i].radius);
  return upper_median_in_place(r);
}

}  // namespace geoskel::detail
