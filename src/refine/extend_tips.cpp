// The skeleton's closed tips stop short of the end of the medial axis. Their last sections are
// the shrinking rings of the cap, which trim_tip_caps drops, and on a sparse tip the front
// crosses its last levels in a few jagged sections, so the last node kept lies up to a few
// radii inside the tube. The points say where the tube ends: at the cap's pole, and the axis
// ends one radius inside it, at the centre of the hemisphere.

#include <algorithm>

#include "detail/median.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_children.hpp"
#include "refine/skeleton_runs.hpp"

namespace geoskel {
namespace {

// The end run that gives a tip its direction reaches this many radii inward.
constexpr double kRunRadii = 3.0;
// The tip's points within this many radii of the run's line are the tube's.
constexpr double kTubeRadii = 1.5;
// The share of those points beyond the tube's end: noise along the normal, a stray point.
constexpr double kBeyondEnd = 0.01;
// The points within this many radii of the far end tell a closed cap from an open end: on a
// hemisphere their median distance from the line is about 0.45 r, on an open rim r.
constexpr double kEndSlabRadii = 0.25;
constexpr double kPoleRadii = 0.75;
// Extensions shorter than this many radii are left out (the tip is where it should be), and
// none is longer than kMaxRadii (a tip node that far inside is not where this can help).
constexpr double kMinRadii = 0.1;
constexpr double kMaxRadii = 3.0;
// Fewer points in the tube behind the tip than this do not resolve it (a sparse scan's twig).
constexpr std::size_t kMinPoints = 24;

struct TipEnd {
  std::size_t tip = 0;
  Vec3 end;
  double radius = 0.0;
};

/// A tip's end run: its nodes (tip first), the line from the innermost to the tip, its radius.
struct TipRun {
  std::size_t tip = 0;
  std::vector<std::size_t> nodes;
  Vec3 direction;  // unit, outward
  double length = 0.0;
  double radius = 0.0;
};

bool tip_run(const Skeleton& skeleton, const detail::SkeletonChildren& kids, std::size_t tip,
             TipRun& out) {
  const double branch_radius =
      detail::median_radius(skeleton, detail::end_run(skeleton, kids, tip, 1e300));
  if (!(branch_radius > 0.0)) return false;
  out.tip = tip;
  out.nodes = detail::end_run(skeleton, kids, tip, kRunRadii * branch_radius);
  if (out.nodes.size() < 3) return false;
  out.radius = detail::median_radius(skeleton, out.nodes);
  const Vec3 chord = skeleton.nodes[tip].position - skeleton.nodes[out.nodes.back()].position;
  out.length = norm(chord);
  if (!(out.length > 0.0) || !(out.radius > 0.0)) return false;
  out.direction = chord / out.length;
  return true;
}

/// The points of each run's nodes, in cloud order (a node in two runs, of a short chain
/// between two tips, gives its points to both).
std::vector<std::vector<Vec3>> run_points(const PointCloud& cloud,
                                          std::span<const std::int32_t> vertex_node,
                                          const std::vector<TipRun>& runs, std::size_t node_count) {
  std::vector<std::vector<std::uint32_t>> runs_of(node_count);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (std::size_t node : runs[r].nodes) runs_of[node].push_back(static_cast<std::uint32_t>(r));
  }
  std::vector<std::vector<Vec3>> points(runs.size());
  for (std::size_t v = 0; v < cloud.size() && v < vertex_node.size(); ++v) {
    const std::int32_t node = vertex_node[v];
    if (node < 0 || static_cast<std::size_t>(node) >= node_count) continue;
    for (std::uint32_t r : runs_of[static_cast<std::size_t>(node)])
      points[r].push_back(cloud.points[v]);
  }
  return points;
}

/// How far beyond the tip the axis goes on, from the run's points in the tube: for a closed
/// cap, one radius short of its pole (the far end of the points beyond the tip). 0 for an open
/// end and where the points do not resolve the tube.
double reach_beyond(const TipRun& run, const Vec3& tip, const std::vector<Vec3>& points) {
  const double r = run.radius;
  std::vector<double> along;
  std::vector<double> off;
  std::size_t behind = 0;
  for (const Vec3& p : points) {
    const Vec3 d = p - tip;
    const double a = dot(d, run.direction);
    const double o = norm(d - run.direction * a);
    if (!(o <= kTubeRadii * r)) continue;
    if (a < 0.0) {
      if (a >= -run.length) ++behind;
      continue;
    }
    along.push_back(a);
    off.push_back(o);
  }
  if (behind < kMinPoints || along.size() < 5) return 0.0;
  std::vector<double> sorted = along;
  const auto rank = static_cast<std::size_t>(
      std::floor((1.0 - kBeyondEnd) * static_cast<double>(sorted.size() - 1)));
  const double far = detail::element_of_rank(sorted, rank);
  std::vector<double> end_offsets;
  for (std::size_t k = 0; k < along.size(); ++k) {
    if (along[k] >= far - kEndSlabRadii * r && along[k] <= far) end_offsets.push_back(off[k]);
  }
  // An open end (a cut stem, a vessel's inlet) stays: its last sections reach the rim. Its
  // points beyond the tip would tell how far (as many as fill the tube at its density behind
  // the tip), but on the suite that misjudged tips more often than it found them.
  if (!(detail::median_in_place(end_offsets) < kPoleRadii * r)) return 0.0;
  return far - r;
}

/// The end of the tube beyond one tip, when it lies beyond the tip.
bool find_tip_end(const Skeleton& skeleton, const TipRun& run, const std::vector<Vec3>& points,
                  TipEnd& out) {
  const Vec3& tip = skeleton.nodes[run.tip].position;
  const double reach = std::min(reach_beyond(run, tip, points), kMaxRadii * run.radius);
  if (!(reach > kMinRadii * run.radius)) return false;
  out.tip = run.tip;
  out.radius = run.radius;
  out.end = tip + run.direction * reach;
  return is_finite(out.end);
}

/// Adds a node at `end`, after `tip`; a root's new node becomes its parent, the new root.
void add_extension(Skeleton& skeleton, const TipEnd& tip_end) {
  SkeletonNode& tip = skeleton.nodes[tip_end.tip];
  SkeletonNode node;
  node.position = tip_end.end;
  node.radius = tip_end.radius;
  node.component = tip.component;
  const auto index = static_cast<std::int32_t>(skeleton.nodes.size());
  if (tip.parent < 0) {
    tip.parent = index;
  } else {
    node.parent = static_cast<std::int32_t>(tip_end.tip);
  }
  skeleton.nodes.push_back(node);
}

}  // namespace

std::vector<std::int32_t> extend_tips(Skeleton& skeleton, const PointCloud& cloud,
                                      std::span<const std::int32_t> vertex_node) {
  const detail::SkeletonChildren kids(skeleton);
  std::vector<TipRun> runs;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    TipRun run;
    if (detail::is_curve_end(skeleton, i, kids.count(i)) && tip_run(skeleton, kids, i, run))
      runs.push_back(std::move(run));
  }
  const std::vector<std::vector<Vec3>> points =
      run_points(cloud, vertex_node, runs, skeleton.size());
  std::vector<TipEnd> ends;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    TipEnd end;
    if (find_tip_end(skeleton, runs[r], points[r], end)) ends.push_back(end);
  }
  if (ends.empty()) {
    std::vector<std::int32_t> same(skeleton.size());
    for (std::size_t i = 0; i < same.size(); ++i) same[i] = static_cast<std::int32_t>(i);
    return same;
  }
  for (const TipEnd& end : ends) add_extension(skeleton, end);
  // A root's extension comes after its tree's nodes.
  return order_parents_first(skeleton);
}

}  // namespace geoskel
