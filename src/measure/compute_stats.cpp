// Measurements of a skeleton: the whole tree, each branch and each branch node.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "geoskel/branches.hpp"
#include "geoskel/stats.hpp"

namespace geoskel {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The window of a branch's outgoing direction and of its local radius, in end-node radii.
constexpr double kDirectionWindowRadii = 2.0;
constexpr double kRadiusWindowRadii = 3.0;

double radius_of(const Skeleton& skeleton, std::uint32_t node) {
  const double r = skeleton.nodes[node].radius;
  return r > 0.0 && std::isfinite(r) ? r : 0.0;
}

Vec3 position_of(const Skeleton& skeleton, std::uint32_t node) {
  return skeleton.nodes[node].position;
}

/// A branch's nodes walked outward from one of its ends.
std::vector<std::uint32_t> walk_from(const Branch& branch, std::uint32_t end) {
  std::vector<std::uint32_t> path = branch.nodes;
  if (path.front() != end) std::reverse(path.begin(), path.end());
  return path;
}

/// The unit chord from the path's first node to its point at arc length 2 r (see stats.hpp).
Vec3 outgoing_direction(const Skeleton& skeleton, const std::vector<std::uint32_t>& path) {
  if (path.size() < 2) return {nan, nan, nan};
  const Vec3 start = position_of(skeleton, path[0]);
  const double window = kDirectionWindowRadii * radius_of(skeleton, path[0]);
  Vec3 end = position_of(skeleton, path[1]);
  double walked = 0.0;
  for (std::size_t i = 1; i < path.size() && window > 0.0; ++i) {
    const Vec3 a = position_of(skeleton, path[i - 1]);
    const Vec3 b = position_of(skeleton, path[i]);
    const double edge = distance(a, b);
    end = b;
    if (walked + edge >= window) {
      end = edge > 0.0 ? lerp(a, b, (window - walked) / edge) : b;
      break;
    }
    walked += edge;
  }
  const Vec3 chord = end - start;
  const double length = norm(chord);
  return length > 0.0 ? chord / length : Vec3{nan, nan, nan};
}

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Median radius of the path's nodes within 3 r of its first node, that node left out.
double local_radius(const Skeleton& skeleton, const std::vector<std::uint32_t>& path) {
  if (path.size() < 2) return radius_of(skeleton, path[0]);
  const double window = kRadiusWindowRadii * radius_of(skeleton, path[0]);
  std::vector<double> radii;
  double walked = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    walked += distance(position_of(skeleton, path[i - 1]), position_of(skeleton, path[i]));
    if (walked > window) break;
    radii.push_back(radius_of(skeleton, path[i]));
  }
  return radii.empty() ? radius_of(skeleton, path[1]) : median_of(radii);
}

double angle_deg(Vec3 a, Vec3 b) {
  if (!is_finite(a) || !is_finite(b)) return nan;
  const double c = std::clamp(dot(a, b), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

BranchStats measure_branch(const Skeleton& skeleton, const Branch& branch) {
  BranchStats s;
  s.parent = branch.parent;
  s.order = branch.order;
  s.first_node = branch.nodes.front();
  s.last_node = branch.nodes.back();
  s.node_count = branch.nodes.size();
  double weighted_radius = 0.0;
  for (std::size_t i = 1; i < branch.nodes.size(); ++i) {
    const double edge = distance(position_of(skeleton, branch.nodes[i - 1]),
                                 position_of(skeleton, branch.nodes[i]));
    s.length += edge;
    weighted_radius +=
        edge * 0.5 *
        (radius_of(skeleton, branch.nodes[i - 1]) + radius_of(skeleton, branch.nodes[i]));
  }
  s.chord_length =
      distance(position_of(skeleton, s.first_node), position_of(skeleton, s.last_node));
  s.tortuosity = s.chord_length > 0.0 ? s.length / s.chord_length : nan;
  s.start_radius = radius_of(skeleton, s.first_node);
  s.end_radius = radius_of(skeleton, s.last_node);
  if (s.length > 0.0) {
    s.mean_radius = weighted_radius / s.length;
  } else {
    for (const std::uint32_t node : branch.nodes) s.mean_radius += radius_of(skeleton, node);
    s.mean_radius /= static_cast<double>(branch.nodes.size());
  }
  s.angle_to_parent_deg = nan;
  return s;
}

/// The branch nodes in the order their first child branch appears (breadth-first): child
/// branches grouped by the node they start from; at a root, the stems sharing their first node.
std::vector<BranchNodeStats> group_branch_nodes(const std::vector<Branch>& branches) {
  std::vector<BranchNodeStats> nodes;
  // Keyed by (first node, is a stem): a root-through stem may start at the branch node its
  // own children leave from, and must not be counted among them.
  std::map<std::pair<std::uint32_t, bool>, std::size_t> index_of_node;
  for (std::size_t b = 0; b < branches.size(); ++b) {
    const std::uint32_t start = branches[b].nodes.front();
    const bool stem = branches[b].parent < 0;
    auto [it, added] = index_of_node.try_emplace({start, stem}, nodes.size());
    if (added) {
      nodes.emplace_back();
      nodes.back().node = start;
      nodes.back().parent_branch = branches[b].parent;
    }
    nodes[it->second].child_branches.push_back(static_cast<std::uint32_t>(b));
  }
  // A stem alone at its first node (a plain root, or the far tip of a root-through branch)
  // does not make a branch node.
  std::erase_if(nodes, [](const BranchNodeStats& n) {
    return n.parent_branch < 0 && n.child_branches.size() < 2;
  });
  return nodes;
}

void measure_branch_node(const Skeleton& skeleton, const std::vector<Branch>& branches,
                         BranchNodeStats& node, std::vector<BranchStats>& branch_stats) {
  std::vector<Vec3> directions;
  if (node.parent_branch >= 0) {
    const std::vector<std::uint32_t> back =
        walk_from(branches[static_cast<std::size_t>(node.parent_branch)], node.node);
    directions.push_back(outgoing_direction(skeleton, back));
    node.parent_radius = local_radius(skeleton, back);
  } else {
    node.parent_radius = nan;
  }
  for (const std::uint32_t child : node.child_branches) {
    const std::vector<std::uint32_t> out = branches[child].nodes;
    const Vec3 direction = outgoing_direction(skeleton, out);
    if (node.parent_branch >= 0) {
      branch_stats[child].angle_to_parent_deg = angle_deg(direction, directions.front() * -1.0);
    }
    directions.push_back(direction);
    const double r = local_radius(skeleton, out);
    node.child_radii.push_back(r);
    node.radius_ratios.push_back(node.parent_branch >= 0 && r > 0.0 ? node.parent_radius / r : nan);
  }
  for (std::size_t i = 0; i < directions.size(); ++i) {
    for (std::size_t j = i + 1; j < directions.size(); ++j) {
      node.pair_angles_deg.push_back(angle_deg(directions[i], directions[j]));
    }
  }
  node.murray_exponent =
      node.parent_branch >= 0 ? murray_exponent(node.parent_radius, node.child_radii) : nan;
}

/// Lateral area and volume of every edge's cone frustum.
void add_frusta(const Skeleton& skeleton, SkeletonStats& stats) {
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    if (parent < 0 || static_cast<std::size_t>(parent) >= skeleton.size()) continue;
    const auto p = static_cast<std::uint32_t>(parent);
    const auto c = static_cast<std::uint32_t>(i);
    const double h = distance(position_of(skeleton, p), position_of(skeleton, c));
    const double a = radius_of(skeleton, p);
    const double b = radius_of(skeleton, c);
    stats.total_length += h;
    stats.surface_area += std::numbers::pi * (a + b) * std::sqrt(h * h + (a - b) * (a - b));
    stats.volume += std::numbers::pi * h * (a * a + a * b + b * b) / 3.0;
  }
}

}  // namespace

SkeletonStats compute_stats(const Skeleton& skeleton) {
  SkeletonStats stats;
  const std::vector<Branch> branches = split_into_branches(skeleton);
  const std::vector<std::uint32_t> strahler = strahler_orders(branches);
  for (std::size_t b = 0; b < branches.size(); ++b) {
    stats.branches.push_back(measure_branch(skeleton, branches[b]));
    stats.branches.back().strahler_order = strahler[b];
    stats.max_order = std::max(stats.max_order, branches[b].order);
    stats.max_strahler_order = std::max(stats.max_strahler_order, strahler[b]);
  }
  stats.branch_nodes = group_branch_nodes(branches);
  for (BranchNodeStats& node : stats.branch_nodes) {
    measure_branch_node(skeleton, branches, node, stats.branches);
  }
  add_frusta(skeleton, stats);
  stats.branch_count = branches.size();
  stats.branch_node_count = count_branch_nodes(skeleton);
  for (const std::uint32_t children : child_counts(skeleton)) {
    if (children == 0) ++stats.tip_count;
  }
  return stats;
}

}  // namespace geoskel
