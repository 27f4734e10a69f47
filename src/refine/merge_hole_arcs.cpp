// Arcs of one ring. Where holes cut a tube's ring into arcs over a few levels, each arc is a
// section of its own: the tree gets a branch node where the ring opens and a short leaf per
// arc, ending where the ring closes again or at the tube's end. drop_hole_tips finds fronts
// that touch the surface far along the tree, beyond a long hole; the arcs of a short hole only
// touch each other at the same levels. The sections of a real fork at one level are separate
// rings, while arcs of one ring fit one circle of the tube's radius together: that is the
// test here.

#include <algorithm>
#include <cmath>
#include <vector>

#include "detail/grouped_indices.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_children.hpp"
#include "refine/skeleton_runs.hpp"
#include "sections/distinct_rings.hpp"

namespace geoskel {
namespace {

// A leaf branch longer than this many tube radii is a branch (as for drop_hole_tips).
constexpr double kMaxArcLength = 8.0;
// The share of a leaf's sections that must close a ring with the points of the same level.
// The fork of a real branch fails at most of its sections: they leave the parent's ring within
// a radius or two.
constexpr double kMinRingShare = 0.6;
// The joined ring's radius within this share of the tube's (a real fork's two rings, when a
// circle fits them at all, give about twice it), and its centre within this many radii of
// each arc's node (an arc's barycenter is at most 2r/pi off the axis).
constexpr double kRadiusTolerance = 0.35;
constexpr double kMaxCentreOffset = 1.2;
constexpr int kMaxRounds = 4;
// The leaf's points' mean graph edge is at most this share of the tube's radius (as for
// drop_hole_tips): in a sparser scan a level's points beside a twig are its neighbours', and a
// ring through a handful of points says nothing. Without this test 5 of the 27 TreePointCloud
// scans lost one or two of their found junctions (with r / 3: 3 scans lost one; with r / 4:
// none, and the suite's tree d5 s2 / holes keeps one false branch, its twigs too thin).
constexpr double kMaxSpacingToRadius = 0.25;

/// The points of every node and of every level, by index into the cloud; only points with
/// both a node and a level.
struct PointGroups {
  detail::GroupedIndices of_node;
  detail::GroupedIndices of_level;
};

PointGroups point_groups(std::span<const std::int32_t> vertex_node,
                         std::span<const std::int32_t> vertex_level, std::size_t node_count) {
  auto grouped = [&](std::size_t v) {
    const std::int32_t node = vertex_node[v];
    return node >= 0 && static_cast<std::size_t>(node) < node_count && vertex_level[v] >= 0;
  };
  std::int32_t top_level = -1;
  for (std::size_t v = 0; v < vertex_node.size(); ++v) {
    if (grouped(v)) top_level = std::max(top_level, vertex_level[v]);
  }
  return {detail::GroupedIndices(
              vertex_node.size(), node_count,
              [&](std::size_t v) { return grouped(v) ? std::int64_t{vertex_node[v]} : -1; }),
          detail::GroupedIndices(
              vertex_node.size(), static_cast<std::size_t>(top_level + 1),
              [&](std::size_t v) { return grouped(v) ? std::int64_t{vertex_level[v]} : -1; })};
}

/// The tube's radius at a split: the median over the branch above it, whose rings are whole
/// (the branch node's own section may already be cut); the node's own radius at a root.
double tube_radius(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                   std::size_t branch) {
  std::vector<std::size_t> above;
  std::vector<double> arc;
  detail::parent_run(skeleton, kids, branch, above, arc);
  if (above.empty()) return skeleton.nodes[branch].radius;
  return detail::median_radius(skeleton, above);
}

/// The circle through `points` when they form one ring of about `radius` around `near`.
detail::SectionCircle one_ring(const std::vector<Vec3>& points, Vec3 near, double radius) {
  if (points.empty()) return {};
  detail::SectionCircle ring = detail::circle_through(points);
  ring.fitted = ring.fitted && std::abs(ring.radius - radius) <= kRadiusTolerance * radius &&
                distance(ring.centre, near) <= kMaxCentreOffset * radius;
  return ring;
}

/// The leaf node's points of its own level and the other points of that level beside them
/// (within kMaxCentreOffset + 1 radii of the node, in other nodes of its component): the rest
/// of its ring if the leaf is an arc. Also the node that the largest share of the others
/// belongs to. Levels count from each component's first, so the component must match too.
struct LevelRing {
  std::vector<Vec3> points;
  std::size_t own = 0;
  std::size_t others = 0;
  std::int64_t other_node = -1;
};

LevelRing level_ring(const Skeleton& skeleton, const PointCloud& cloud, const PointGroups& groups,
                     std::span<const std::int32_t> vertex_node,
                     std::span<const std::int32_t> vertex_level, const std::vector<bool>& in_leaf,
                     std::size_t index, double radius) {
  const SkeletonNode& node = skeleton.nodes[index];
  LevelRing ring;
  // A smoothed skeleton's node may hold points of several levels, or none.
  for (std::uint32_t v : groups.of_node.of(index)) {
    if (vertex_level[v] == node.level) ring.points.push_back(cloud.points[v]);
  }
  ring.own = ring.points.size();
  if (node.level < 0 || static_cast<std::size_t>(node.level) >= groups.of_level.row_count())
    return ring;
  std::vector<std::int32_t> owners;
  const double reach = (kMaxCentreOffset + 1.0) * radius;
  for (std::uint32_t v : groups.of_level.of(static_cast<std::size_t>(node.level))) {
    const std::int32_t owner = vertex_node[v];
    if (in_leaf[static_cast<std::size_t>(owner)]) continue;
    if (skeleton.nodes[static_cast<std::size_t>(owner)].component != node.component) continue;
    if (distance(cloud.points[v], node.position) > reach) continue;
    ring.points.push_back(cloud.points[v]);
    owners.push_back(owner);
  }
  ring.others = owners.size();
  if (owners.empty()) return ring;
  std::sort(owners.begin(), owners.end());
  std::size_t best_count = 0;
  for (std::size_t k = 0; k < owners.size();) {
    std::size_t end = k;
    while (end < owners.size() && owners[end] == owners[k]) ++end;
    if (end - k > best_count) {
      best_count = end - k;
      ring.other_node = owners[k];
    }
    k = end;
  }
  return ring;
}

/// One arc merged into the sections beside it: where each of its nodes goes.
struct ArcMerge {
  std::vector<std::size_t> arc;    // the leaf's nodes
  std::vector<std::int64_t> into;  // per arc node, the node of the same level it joins, or -1
  std::vector<detail::SectionCircle> rings;
};

/// The mean of the points' spacing over the nodes' points.
double mean_spacing(const std::vector<std::size_t>& nodes, const PointGroups& groups,
                    const std::vector<float>& spacing) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t node : nodes) {
    for (std::uint32_t v : groups.of_node.of(node)) sum += spacing[v];
    count += groups.of_node.of(node).size();
  }
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

/// Each point's node and level, and the points' spacing, as merge_round sees them.
struct PointLabelsView {
  std::span<const std::int32_t> node;
  std::span<const std::int32_t> level;
  const std::vector<float>& spacing;
};

/// The merge of the leaf ending at `tip`, or an empty one when it is not an arc of a ring.
ArcMerge arc_merge(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                   const PointCloud& cloud, const PointGroups& groups,
                   const PointLabelsView& labels, std::size_t tip, std::vector<bool>& in_leaf) {
  const detail::LeafBranch leaf = detail::leaf_branch(skeleton, kids, tip);
  if (leaf.chain.empty()) return {};
  const double radius = tube_radius(skeleton, kids, leaf.branch_node);
  if (!(radius > 0.0) || leaf.length > kMaxArcLength * radius) return {};
  if (mean_spacing(leaf.chain, groups, labels.spacing) > kMaxSpacingToRadius * radius) return {};
  for (std::size_t node : leaf.chain) in_leaf[node] = true;
  ArcMerge merge;
  merge.arc = leaf.chain;
  std::size_t rings = 0;
  for (std::size_t node : leaf.chain) {
    const SkeletonNode& a = skeleton.nodes[node];
    const LevelRing level =
        level_ring(skeleton, cloud, groups, labels.node, labels.level, in_leaf, node, radius);
    detail::SectionCircle ring;
    // The others must be a good part of the ring, not a few points of a neighbouring level; a
    // node without points of its own is no arc.
    if (level.own > 0 && level.others >= level.own / 2)
      ring = one_ring(level.points, a.position, radius);
    std::int64_t into = -1;
    if (ring.fitted && level.other_node >= 0 &&
        skeleton.nodes[static_cast<std::size_t>(level.other_node)].level == a.level)
      into = level.other_node;
    merge.into.push_back(into);
    merge.rings.push_back(ring);
    if (ring.fitted) ++rings;
  }
  for (std::size_t node : leaf.chain) in_leaf[node] = false;
  if (static_cast<double>(rings) < kMinRingShare * static_cast<double>(leaf.chain.size()))
    return {};
  return merge;
}

/// One round over every tip; returns the old-to-new node map, or an empty one when no arc was
/// found. `vertex_node` is updated to the new nodes.
std::vector<std::int32_t> merge_round(Skeleton& skeleton, const PointCloud& cloud,
                                      const std::vector<float>& spacing,
                                      std::span<std::int32_t> vertex_node,
                                      std::span<const std::int32_t> vertex_level) {
  const std::size_t count = skeleton.size();
  const detail::SkeletonChildren kids(skeleton);
  const PointGroups groups = point_groups(vertex_node, vertex_level, count);
  std::vector<bool> keep(count, true);
  std::vector<bool> in_leaf(count, false);
  std::vector<bool> changed(count, false);
  std::vector<std::int64_t> joined(count, -1);
  bool any = false;
  for (std::size_t tip = 0; tip < count; ++tip) {
    if (kids.count(tip) != 0 || skeleton.nodes[tip].parent < 0) continue;
    const ArcMerge merge = arc_merge(skeleton, kids, cloud, groups,
                                     {vertex_node, vertex_level, spacing}, tip, in_leaf);
    if (merge.arc.empty()) continue;
    // An arc whose sections took in another arc this round, or that would join one merged
    // away, waits for the next round, when the tree shows what is left of it.
    const bool settled = std::none_of(merge.arc.begin(), merge.arc.end(),
                                      [&](std::size_t a) { return changed[a]; }) &&
                         std::all_of(merge.into.begin(), merge.into.end(), [&](std::int64_t b) {
                           return b < 0 || keep[static_cast<std::size_t>(b)];
                         });
    if (!settled) continue;
    any = true;
    for (std::size_t k = 0; k < merge.arc.size(); ++k) {
      const std::size_t a = merge.arc[k];
      keep[a] = false;
      if (merge.into[k] < 0) continue;
      const auto b = static_cast<std::size_t>(merge.into[k]);
      joined[a] = merge.into[k];
      changed[b] = true;
      skeleton.nodes[b].position = merge.rings[k].centre;
      skeleton.nodes[b].radius = merge.rings[k].radius;
    }
  }
  if (!any) return {};
  std::vector<std::int32_t> remap = keep_nodes(skeleton, keep);
  for (std::size_t i = 0; i < count; ++i) {
    if (joined[i] >= 0) remap[i] = remap[static_cast<std::size_t>(joined[i])];
  }
  for (std::int32_t& node : vertex_node) {
    if (node >= 0) node = remap[static_cast<std::size_t>(node)];
  }
  return remap;
}

}  // namespace

std::vector<std::int32_t> merge_hole_arcs(Skeleton& skeleton, const PointCloud& cloud,
                                          const NeighborhoodGraph& graph,
                                          std::span<const std::int32_t> vertex_node,
                                          std::span<const std::int32_t> vertex_level) {
  std::vector<std::int32_t> remap(skeleton.size());
  for (std::size_t i = 0; i < remap.size(); ++i) remap[i] = static_cast<std::int32_t>(i);
  if (vertex_node.size() != cloud.size() || vertex_level.size() != cloud.size() ||
      graph.vertex_count() != cloud.size())
    return remap;
  const std::vector<float> spacing = vertex_spacing(graph);
  std::vector<std::int32_t> node_of(vertex_node.begin(), vertex_node.end());
  for (std::int32_t& node : node_of) {
    if (node >= static_cast<std::int32_t>(skeleton.size())) node = -1;
  }
  for (int round = 0; round < kMaxRounds; ++round) {
    const std::vector<std::int32_t> step =
        merge_round(skeleton, cloud, spacing, node_of, vertex_level);
    if (step.empty()) break;
    remap = compose_node_maps(remap, step);
  }
  return remap;
}

}  // namespace geoskel
