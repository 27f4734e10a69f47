// Nodes re-centred on the tube's cross-section. A level set is a cross-section of its tube only
// where the geodesic front runs along the tube. Around a tight bend, on a helix, or on a tube
// seen from one side the front runs obliquely: one section of the one-sided U's bend spans 3.4
// radii along the tube, and neither its barycenter nor a cylinder through a bent stretch of
// such sections lies on the axis (nodes up to 1.3 r off). Once the skeleton is linked, the
// chain gives the tube's direction at each node, and the cloud points in a thin slab across
// that direction are a true cross-section, whatever the level sets did: its circle's centre is
// the axis point.

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "detail/grouped_indices.hpp"
#include "detail/median.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_children.hpp"
#include "sections/fit_section_circle.hpp"

namespace geoskel {
namespace {

// A node this close (in its radii, along the chain) to the chain's end stays: at a tip the
// slab cuts the cap, at a branch node the crotch.
constexpr double kEndReach = 1.5;
// The chain's direction at a node: the principal direction of the chain's nodes within this
// many radii of it (by distance, not arc length: the nodes of oblique sections zig-zag along
// the axis, and their arc length runs out after a few of them), and at least this many nodes.
constexpr double kTangentReach = 2.0;
constexpr std::size_t kMinTangentNodes = 5;
// The walk along the chain stops past this many tangent reaches; any walk by distance along a
// chain stops after this many steps.
constexpr double kTangentWalkStop = 1.5;
constexpr int kMaxChainSteps = 64;
// The points come from the nodes within this many radii along the chain (an oblique section's
// points belong to nodes up to a few radii away) and lie within this many radii of the node
// (the ring is within a radius of the axis, and the node within kMaxMove of it).
constexpr double kPointChainReach = 4.0;
// The source walk also settles kEndReach, so it must reach at least that far.
static_assert(kPointChainReach >= kEndReach);
constexpr double kPointReach = 2.5;
// Of a node's points, every k-th, k its point count over this (rounded down): a dense cloud's
// slab holds thousands of points, far more than a circle needs.
constexpr std::size_t kMaxPointsPerNode = 64;
// The slab's half-thickness, in radii, and the fewest points it must hold.
constexpr double kSlabHalfWidth = 0.15;
constexpr std::size_t kMinSlabPoints = 24;
// The slab's circle is trusted where its points lie on it (median deviation as a share of its
// radius, as for the section circles), its radius is within these shares of the node's, and
// the node moves at most kMaxMove radii.
constexpr double kMaxMedianDeviation = 0.12;
constexpr double kMinRadiusRatio = 0.3;
constexpr double kMaxRadiusRatio = 3.0;
constexpr double kMaxMove = 1.2;
// A node's circle must agree in radius with those along its chain (agree_along_chains). On
// the suite this took the rows at 10 % noise back to within 0.003 r of their figures without
// the slabs (Y 0.053 -> 0.043 r, against 0.041), where no agreement asked left 13 rows worse;
// the mean of means went 0.0489 -> 0.0488 r (0.07 gave 0.0487, 0.05 0.0489).
constexpr double kRadiusAgreement = 0.1;
constexpr double kAgreementReach = 2.0;
constexpr std::size_t kMinAgreeing = 3;

/// The skeleton's tree: children lists and the positions before any node moved.
struct TreeView {
  const Skeleton& skeleton;
  const detail::SkeletonChildren& kids;
  const std::vector<Vec3>& position;  // the positions before any node moved

  std::int64_t up(std::size_t node) const { return skeleton.nodes[node].parent; }
  /// The parent, where it is a chain node (exactly one child); -1 otherwise.
  std::int64_t chain_up(std::size_t node) const {
    const std::int64_t parent = up(node);
    return parent >= 0 && kids.count(static_cast<std::size_t>(parent)) == 1 ? parent : -1;
  }
  /// The only child, -1 where there is none or several.
  std::int64_t chain_down(std::size_t node) const {
    return kids.count(node) == 1 ? std::int64_t{kids.of(node)[0]} : -1;
  }
};

/// Calls visit(n, d) for the chain's nodes n each way from `node` (up through chain nodes,
/// down through only children), d their distance from it, until one lies farther than `stop`
/// or kMaxChainSteps were taken.
template <class Visit>
void for_each_chain_node_near(const TreeView& tree, std::size_t node, double stop,
                              const Visit& visit) {
  const Vec3 at = tree.position[node];
  for (const bool upwards : {true, false}) {
    std::int64_t next = upwards ? tree.chain_up(node) : tree.chain_down(node);
    for (int k = 0; k < kMaxChainSteps && next >= 0; ++k) {
      const auto n = static_cast<std::size_t>(next);
      const double d = distance(tree.position[n], at);
      if (d > stop) break;
      visit(n, d);
      next = upwards ? tree.chain_up(n) : tree.chain_down(n);
    }
  }
}

/// The chain's direction at `node` (kTangentReach), nothing where too few nodes give it.
std::optional<Vec3> chain_direction(const TreeView& tree, std::size_t node, double radius) {
  const Vec3 at = tree.position[node];
  const double reach = kTangentReach * radius;
  std::vector<Vec3> near{at};
  for_each_chain_node_near(tree, node, kTangentWalkStop * reach, [&](std::size_t n, double d) {
    if (d <= reach) near.push_back(tree.position[n]);
  });
  if (near.size() < kMinTangentNodes) return std::nullopt;
  return detail::principal_direction(near);
}

/// How far a chain runs on from a node, each way, along its curve: to its end, or past the
/// reach asked for.
struct ChainArcs {
  double up = 0.0;
  double down = 0.0;
};

/// The nodes whose points the slab may hold: along the chain each way up to `reach` of curve,
/// and the node where the chain ends if that comes first (a branch node holds the merged rings
/// of its branches' first stretch once placing them dropped those nodes). Not the other
/// branches of a junction: a twig leaving a trunk runs through the trunk's slabs nearby.
ChainArcs chain_sources(const TreeView& tree, std::size_t node, double reach,
                        std::vector<std::size_t>& out) {
  out.assign(1, node);
  ChainArcs arcs;
  for (std::size_t at = node; arcs.up <= reach && tree.up(at) >= 0;) {
    const auto parent = static_cast<std::size_t>(tree.up(at));
    arcs.up += distance(tree.position[at], tree.position[parent]);
    out.push_back(parent);
    if (tree.kids.count(parent) != 1) break;
    at = parent;
  }
  for (std::size_t at = node; arcs.down <= reach && tree.kids.count(at) == 1;) {
    const std::size_t child = tree.kids.of(at)[0];
    arcs.down += distance(tree.position[at], tree.position[child]);
    out.push_back(child);
    at = child;
  }
  return arcs;
}

std::optional<detail::SectionCircle> cross_section(const std::vector<Vec3>& slab, Vec3 at,
                                                   Vec3 axis, double radius) {
  if (slab.size() < kMinSlabPoints) return std::nullopt;
  const detail::SectionCircle circle = detail::circle_across(slab, at, axis);
  if (!circle.fitted || circle.radius < kMinRadiusRatio * radius ||
      circle.radius > kMaxRadiusRatio * radius || distance(circle.centre, at) > kMaxMove * radius)
    return std::nullopt;
  if (detail::median_deviation_across(slab, circle, axis) > kMaxMedianDeviation * circle.radius)
    return std::nullopt;
  return circle;
}

/// A ball around a node's points: their barycenter and the largest distance from it.
struct Ball {
  Vec3 centre{0, 0, 0};
  double radius = 0.0;
};

/// Each node's ball, so that a slab can pass over the nodes none of whose points it can hold
/// (at 1M points a node holds about 340, and a slab's chain about 60 nodes).
std::vector<Ball> bounding_balls(const PointCloud& cloud, const detail::GroupedIndices& members) {
  std::vector<Ball> balls(members.row_count());
  const auto signed_count = static_cast<std::int64_t>(balls.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto node = static_cast<std::size_t>(s);
    const std::span<const std::uint32_t> points = members.of(node);
    if (points.empty()) continue;
    Vec3 sum{0, 0, 0};
    for (const std::uint32_t v : points) sum = sum + cloud.points[v];
    Ball& ball = balls[node];
    ball.centre = sum / static_cast<double>(points.size());
    for (const std::uint32_t v : points)
      ball.radius = std::max(ball.radius, distance(cloud.points[v], ball.centre));
  }
  return balls;
}

/// Whether each node's circle has a radius within kRadiusAgreement of the median of the
/// circles along its chain within kAgreementReach of its radii (itself included, at least
/// kMinAgreeing of them): a tube's radius changes slowly along it, while a slab that holds only
/// part of its ring (the rest of the points labelled to a node beyond the chain's end) gives a
/// smaller circle off the axis.
std::vector<bool> agree_along_chains(
    const TreeView& tree, const std::vector<std::optional<detail::SectionCircle>>& circle) {
  const std::size_t count = circle.size();
  std::vector<bool> agrees(count, false);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel
  {
    std::vector<double> radii;
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t s = 0; s < signed_count; ++s) {
      const auto node = static_cast<std::size_t>(s);
      if (!circle[node]) continue;
      const double reach = kAgreementReach * tree.skeleton.nodes[node].radius;
      radii.assign(1, circle[node]->radius);
      for_each_chain_node_near(tree, node, reach, [&](std::size_t n, double /*distance*/) {
        if (circle[n]) radii.push_back(circle[n]->radius);
      });
      if (radii.size() < kMinAgreeing) continue;
      const double median = detail::median_in_place(radii);
      agrees[node] = std::abs(circle[node]->radius - median) <= kRadiusAgreement * median;
    }
  }
  return agrees;
}

}  // namespace

std::vector<bool> center_on_cross_sections(Skeleton& skeleton, const PointCloud& cloud,
                                           std::span<const std::int32_t> vertex_node) {
  const std::size_t count = skeleton.size();
  std::vector<bool> moved(count, false);
  if (vertex_node.size() != cloud.size() || count == 0) return moved;
  const detail::SkeletonChildren kids(skeleton);
  const detail::GroupedIndices members(vertex_node, count);
  std::vector<Vec3> position(count);
  for (std::size_t i = 0; i < count; ++i) position[i] = skeleton.nodes[i].position;
  const TreeView tree{skeleton, kids, position};
  const std::vector<Ball> balls = bounding_balls(cloud, members);
  // Every node is fitted from the positions before any moved, so that the result does not
  // depend on the order (nor on the threads).
  std::vector<std::optional<detail::SectionCircle>> circle(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel
  {
    std::vector<std::size_t> sources;
    std::vector<Vec3> slab;
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t s = 0; s < signed_count; ++s) {
      const auto node = static_cast<std::size_t>(s);
      const double radius = skeleton.nodes[node].radius;
      if (tree.up(node) < 0 || kids.count(node) != 1 || !(radius > 0.0)) continue;
      // The walk that lists the point sources also says how far the chain runs on each way.
      const ChainArcs arcs = chain_sources(tree, node, kPointChainReach * radius, sources);
      if (std::min(arcs.up, arcs.down) < kEndReach * radius) continue;
      const std::optional<Vec3> axis = chain_direction(tree, node, radius);
      if (!axis) continue;
      const Vec3 at = position[node];
      slab.clear();
      for (const std::size_t source : sources) {
        const Ball& ball = balls[source];
        const Vec3 to = ball.centre - at;
        if (std::abs(dot(to, *axis)) > kSlabHalfWidth * radius + ball.radius ||
            norm(to) > kPointReach * radius + ball.radius)
          continue;  // none of its points can be in the slab
        const std::span<const std::uint32_t> points = members.of(source);
        const std::size_t stride = std::max<std::size_t>(1, points.size() / kMaxPointsPerNode);
        for (std::size_t k = 0; k < points.size(); k += stride) {
          const std::uint32_t v = points[k];
          const Vec3 d = cloud.points[v] - at;
          if (std::abs(dot(d, *axis)) <= kSlabHalfWidth * radius &&
              dot(d, d) <= kPointReach * kPointReach * radius * radius)
            slab.push_back(cloud.points[v]);
        }
      }
      circle[node] = cross_section(slab, at, *axis, radius);
    }
  }
  const std::vector<bool> agrees = agree_along_chains(tree, circle);
  for (std::size_t i = 0; i < count; ++i) {
    if (!circle[i] || !agrees[i]) continue;
    skeleton.nodes[i].position = circle[i]->centre;
    moved[i] = true;
  }
  return moved;
}

}  // namespace geoskel
