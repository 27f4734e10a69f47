// Branch nodes where the branches meet. A level set splits only once it has passed the crotch,
// about r / sin(half the branching angle) beyond the junction, so the raw branch node lands late
// (the paper's open problem) and the sections before it are merged rings whose centroids sit in
// the crotch, outside the shape. Here every branch node is moved to the least-squares meeting
// point of straight fits of its parent branch and of its child branches, and the merged nodes
// between that point and the split are dropped. A child that points back towards the source
// (a twig leaning up, the source at the top of the trunk) is split off early instead, before
// the fronts reach the junction: there the node moves forward onto the junction. Close cascades
// of branch nodes (a three-way split resolved over two levels) are first collapsed into one.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "detail/median.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_children.hpp"
#include "refine/skeleton_runs.hpp"

namespace geoskel {
namespace {

using detail::child_run;
using detail::median_radius;
using detail::parent_run;

struct Line {
  Vec3 point;
  Vec3 direction;  // unit
  bool valid = false;
};

Line fit_line(const Skeleton& skeleton, const std::vector<std::size_t>& nodes) {
  Line line;
  if (nodes.size() < 3) return line;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i : nodes) {
    const Vec3& p = skeleton.nodes[i].position;
    mean += Eigen::Vector3d(p.x, p.y, p.z);
  }
  mean /= static_cast<double>(nodes.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t i : nodes) {
    const Vec3& p = skeleton.nodes[i].position;
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - mean;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const Eigen::Vector3d axis = solver.eigenvectors().col(2);
  line.point = {mean.x(), mean.y(), mean.z()};
  line.direction = {axis.x(), axis.y(), axis.z()};
  line.valid = solver.eigenvalues()(2) > 0.0;
  return line;
}

/// Least-squares point nearest to all lines; false when they are (nearly) parallel.
bool meeting_point(const std::vector<Line>& lines, Vec3& out) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Line& line : lines) {
    const Eigen::Vector3d u(line.direction.x, line.direction.y, line.direction.z);
    const Eigen::Matrix3d projector = Eigen::Matrix3d::Identity() - u * u.transpose();
    a += projector;
    b += projector * Eigen::Vector3d(line.point.x, line.point.y, line.point.z);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(a);
  if (solver.eigenvalues()(0) < 0.05 * static_cast<double>(lines.size())) return false;
  const Eigen::Vector3d x = a.ldlt().solve(b);
  out = {x.x(), x.y(), x.z()};
  return is_finite(out);
}

// Branch nodes closer than this many radii along the skeleton are one junction. A split is only
// seen once the level sets have passed its crotch, r / sin(theta / 2) beyond the junction for
// branches theta apart: 1.41 r for a right-angle split, so two splits nearer than that cannot
// be told apart from one split into three. Measured on the quality suite (154 cases): with 1 r,
// branch-node counts were exact in 75.3 % of the cases, with 1.5 r in 85.7 % (mean distance
// 0.141 -> 0.136 r); 2 r gave the same as 1.5 r.
constexpr double kCascadeFactor = 1.5;

/// Collapses branch nodes whose parent branch node is closer than `factor` times the radius of
/// the chain between them: the children of the lower one move up. Returns the nodes to drop.
std::vector<bool> collapse_cascades(Skeleton& skeleton, double factor) {
  std::vector<bool> keep(skeleton.size(), true);
  const detail::SkeletonChildren kids(skeleton);
  std::vector<std::size_t> chain;
  std::vector<double> arc;
  // Deepest first, so a cascade of several collapses onto its top.
  for (std::size_t b = skeleton.size(); b-- > 0;) {
    if (kids.count(b) < 2 || skeleton.nodes[b].parent < 0) continue;
    parent_run(skeleton, kids, b, chain, arc);
    const std::size_t top = chain.back();
    if (kids.count(top) < 2) continue;  // reached a root, not a branch node
    std::vector<std::size_t> between(chain.begin(), chain.end() - 1);
    between.push_back(b);
    const double radius = median_radius(skeleton, between);
    if (arc.back() >= factor * radius) continue;
    for (std::size_t i : between) keep[i] = false;
  }
  return keep;
}

/// A child branch's straight start: its line and radius, and how long the branch runs on.
struct ChildFit {
  std::uint32_t first = 0;  // the child node the branch starts with
  Line line;
  double radius = 0.0;
  double length = 0.0;
  std::vector<std::size_t> fitted;  // the nodes the line is fitted through
};

double run_length(const Skeleton& skeleton, std::size_t branch,
                  const std::vector<std::size_t>& run) {
  double length = 0.0;
  std::size_t previous = branch;
  for (std::size_t node : run) {
    length += distance(skeleton.nodes[previous].position, skeleton.nodes[node].position);
    previous = node;
  }
  return length;
}

/// The first nodes of a run, over `length` of curve from its first node (the edge from the
/// branch node into the run spans the merged zone and can be long), and at least four nodes.
std::vector<std::size_t> leading_nodes(const Skeleton& skeleton,
                                       const std::vector<std::size_t>& run, double length) {
  std::vector<std::size_t> out;
  double arc = 0.0;
  for (std::size_t k = 0; k < run.size(); ++k) {
    if (k > 0)
      arc += distance(skeleton.nodes[run[k - 1]].position, skeleton.nodes[run[k]].position);
    if (arc > length && out.size() >= 4) break;
    out.push_back(run[k]);
  }
  return out;
}

/// Lines of the child branches, longest first. Children shorter than two of their radii (a
/// stub the pruning kept) say nothing reliable about a direction and are left out while at
/// least two real branches remain.
std::vector<ChildFit> fit_children(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                                   std::size_t branch) {
  std::vector<ChildFit> fits;
  for (std::uint32_t child : kids.of(branch)) {
    const std::vector<std::size_t> whole = child_run(skeleton, kids, branch, child);
    ChildFit fit;
    fit.first = child;
    fit.radius = median_radius(skeleton, whole);
    fit.length = run_length(skeleton, branch, whole);
    const std::vector<std::size_t> start = leading_nodes(skeleton, whole, 4.0 * fit.radius);
    fit.line = fit_line(skeleton, start);
    fit.fitted = start;
    if (!fit.line.valid || fit.radius <= 0.0) continue;
    // Orient away from the branch node.
    const Vec3 along =
        skeleton.nodes[start.back()].position - skeleton.nodes[start.front()].position;
    if (dot(fit.line.direction, along) < 0) fit.line.direction = fit.line.direction * -1.0;
    fits.push_back(fit);
  }
  std::stable_sort(fits.begin(), fits.end(),
                   [](const ChildFit& a, const ChildFit& b) { return a.length > b.length; });
  std::size_t real = 0;
  while (real < fits.size() && fits[real].length >= 2.0 * fits[real].radius) ++real;
  if (real >= 2) fits.resize(real);
  return fits;
}

// A merged section's ring holds the parent tube and part of a child's: its radius is inflated
// or its centre pulled off the parent's axis by more than these shares of the parent's radius.
constexpr double kMergedRadiusRatio = 1.3;
constexpr double kMergedOffset = 0.5;

/// Distance from `p` to the infinite line.
double distance_to_line(const Vec3& p, const Line& line) {
  const Vec3 off = p - line.point;
  return norm(off - line.direction * dot(off, line.direction));
}

/// The parent branch's straight stretch beyond the merged zone: nodes from 1.5 crotch along
/// the chain, over four arm radii, skipping the inflated rings of the merged zone (their jumps
/// can carry it far down the chain when their centres zig-zag). Where that leaves fewer than
/// three nodes, all of a short parent past the crotch itself, then without skipping. Nearest
/// the branch first.
std::vector<std::size_t> parent_window(const Skeleton& skeleton,
                                       const std::vector<std::size_t>& chain,
                                       const std::vector<double>& arc, double crotch,
                                       double arm_radius) {
  const double tube = median_radius(skeleton, chain);
  std::vector<std::size_t> window;
  for (const double from : {1.5 * crotch, crotch}) {
    for (const bool skip_inflated : {true, false}) {
      window.clear();
      double first = -1.0;
      for (std::size_t k = 0; k < chain.size(); ++k) {
        if (arc[k] <= from) continue;
        if (first < 0.0 && skip_inflated &&
            skeleton.nodes[chain[k]].radius > kMergedRadiusRatio * tube) {
          continue;
        }
        if (first < 0.0) first = arc[k];
        if (arc[k] >= first + 4.0 * arm_radius && from > crotch) break;
        window.push_back(chain[k]);
      }
      if (window.size() >= 3) return window;
    }
  }
  return window;
}

/// Drops the parent nodes next to the branch node that belong to the merged zone: up to the
/// first that lies at least `reach` before the junction along the parent's direction, near the
/// parent's line and not inflated, and never one farther than `zone` from the junction. Returns
/// the first parent node kept.
std::size_t drop_merged_parent_nodes(const Skeleton& skeleton, std::size_t branch,
                                     const std::vector<std::size_t>& chain, const Vec3& junction,
                                     const Line& parent, double parent_radius, double reach,
                                     double zone, std::vector<bool>& keep) {
  std::size_t first_kept = branch;
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const SkeletonNode& node = skeleton.nodes[chain[k]];
    // The merged zone ends at the split or where the junction could lie at the farthest
    // (fit_junction), whichever is farther. Where
    // the parent's line is fitted through scraps (the rims of a tube seen from one side, split
    // apart before the junction), no node of the real parent lies near it, and without this
    // bound the whole parent branch went: the one-sided Y's source arm became one edge
    // (0.344 -> 0.107 r, branch error 1.658 -> 0.588 r with it).
    if (distance(node.position, junction) > zone) break;
    const bool clean = dot(junction - node.position, parent.direction) >= reach &&
                       distance_to_line(node.position, parent) <= kMergedOffset * parent_radius &&
                       node.radius <= kMergedRadiusRatio * parent_radius;
    if (clean) break;
    keep[chain[k]] = false;
    first_kept = chain[k + 1];
  }
  return first_kept;
}

// A child branch continues its parent when their directions are closer than this (about 45
// degrees).
constexpr double kContinuationCos = 0.7;

/// How far before the junction the parent's sections can hold the footprint of a child that
/// points back towards the source (the early split): the child leaves the parent's surface
/// parent_radius / sin(phi) along its axis, phi its angle to the way back, and its own surface
/// reaches radius / sin(phi) beyond that. The child that continues the parent has none.
double early_reach(const std::vector<ChildFit>& children, const Line& parent,
                   double parent_radius) {
  const ChildFit* continuation = nullptr;
  for (const ChildFit& child : children) {
    if (dot(child.line.direction, parent.direction) < kContinuationCos) continue;
    if (continuation == nullptr || child.radius > continuation->radius) continuation = &child;
  }
  double reach = 0.0;
  for (const ChildFit& child : children) {
    if (&child == continuation) continue;
    const double cos_phi = std::clamp(-dot(child.line.direction, parent.direction), -1.0, 1.0);
    const double sin_phi = std::max(std::sqrt(1.0 - cos_phi * cos_phi), 0.2);
    reach = std::max(reach, (parent_radius * std::max(cos_phi, 0.0) + child.radius) / sin_phi);
  }
  return std::min(reach, 2.0 * parent_radius);
}

/// Drops each child's leading nodes that lie behind the junction along the child's own line
/// (sections of the continuing tube before an early split, or merged rings); the last node of
/// a child's run always stays.
void drop_children_behind(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                          const std::vector<ChildFit>& children, std::size_t branch,
                          const Vec3& junction, std::vector<bool>& keep) {
  for (const ChildFit& child : children) {
    const std::vector<std::size_t> run = child_run(skeleton, kids, branch, child.first);
    for (std::size_t k = 0; k + 1 < run.size(); ++k) {
      if (dot(skeleton.nodes[run[k]].position - junction, child.line.direction) > 0.0) break;
      keep[run[k]] = false;
    }
  }
}

// The level sets can split later than the merged zone of the branches' own radii and angle
// (2 crotch + r) says: at the thin twigs of a planar scan, whose contours the bridges join
// across a plane spacing, the raw branch node of a three-way split came 1.25 beyond its
// junction, against 1.18 for that zone. A junction up to this many such zones back is taken.
// Measured on the quality suite against taking none beyond one zone: 4 rows better and none
// worse, among them tree d5 s2 planar 0.372 -> 0.311 r (branch error 1.345 -> 1.030 r) and
// tree d4 s2 planar 0.138 -> 0.092 r. Without also dropping the merged parent nodes up to the
// split, d5 s2 planar lost a branch node (0.307 r, branch error 1.306 r). No junction of the
// suite lay beyond two zones; the bound keeps off the meeting point of near-parallel lines.
constexpr double kMaxLateness = 2.0;

/// Where the branches of one branch node meet: the least-squares meeting point of its child
/// branches' lines and its parent's line beyond the merged zone, with what placing it needs.
struct Junction {
  Vec3 point;
  Line parent;
  double parent_radius = 0.0;
  std::vector<ChildFit> children;
  std::vector<std::size_t> chain;   // the parent's run, nearest the branch node first
  std::vector<std::size_t> window;  // the parent's nodes its line is fitted through
  double zone = 0.0;                // how far from the point the merged zone can reach
};

std::optional<Junction> fit_junction(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                                     std::size_t branch) {
  Junction junction;
  junction.children = fit_children(skeleton, kids, branch);
  if (junction.children.size() < 2) return std::nullopt;
  std::vector<Line> lines;
  double arm_radius = 0.0;
  double min_cos = 1.0;
  for (std::size_t a = 0; a < junction.children.size(); ++a) {
    const ChildFit& child = junction.children[a];
    lines.push_back(child.line);
    arm_radius = std::max(arm_radius, child.radius);
    for (std::size_t b = 0; b < a; ++b) {
      min_cos = std::min(min_cos, dot(child.line.direction, junction.children[b].line.direction));
    }
  }
  // The merged zone reaches about r / sin(theta) before the split, theta half the smallest angle
  // between child branches; the parent is fitted beyond it.
  const double half_angle = 0.5 * std::acos(std::clamp(min_cos, -1.0, 1.0));
  const double crotch = arm_radius / std::max(std::sin(half_angle), 0.2);
  std::vector<double> arc;
  parent_run(skeleton, kids, branch, junction.chain, arc);
  junction.window = parent_window(skeleton, junction.chain, arc, crotch, arm_radius);
  const std::vector<std::size_t>& window = junction.window;
  junction.parent = fit_line(skeleton, window);
  if (!junction.parent.valid) return std::nullopt;
  // Towards the branch node along the chain (the window lists the nodes nearest it first).
  const Vec3 towards =
      skeleton.nodes[window.front()].position - skeleton.nodes[window.back()].position;
  if (dot(junction.parent.direction, towards) < 0)
    junction.parent.direction = junction.parent.direction * -1.0;
  lines.push_back(junction.parent);
  if (!meeting_point(lines, junction.point)) return std::nullopt;
  const double zone = 2.0 * crotch + arm_radius;
  const double late = distance(junction.point, skeleton.nodes[branch].position);
  if (late > kMaxLateness * zone) return std::nullopt;
  // Every section between the junction and the split is merged, however far the split came.
  junction.zone = std::max(zone, late);
  junction.parent_radius = median_radius(skeleton, window);
  return junction;
}

/// Moves one branch node to where its branches meet and marks the merged nodes around it. A
/// split seen late (the usual case) moves back along the parent; one seen early (a child that
/// points back towards the source is reached from the parent's surface before the fronts pass
/// the junction, or merged rings whose fitted centres fall short of it) moves forward.
void place_one(Skeleton& skeleton, const detail::SkeletonChildren& kids, std::size_t branch,
               std::vector<bool>& keep) {
  const std::optional<Junction> junction = fit_junction(skeleton, kids, branch);
  if (!junction) return;
  double reach = 0.0;
  if (dot(skeleton.nodes[branch].position - junction->point, junction->parent.direction) < 0.0) {
    reach = early_reach(junction->children, junction->parent, junction->parent_radius);
    drop_children_behind(skeleton, kids, junction->children, branch, junction->point, keep);
  }
  const std::size_t first_kept =
      drop_merged_parent_nodes(skeleton, branch, junction->chain, junction->point, junction->parent,
                               junction->parent_radius, reach, junction->zone, keep);
  skeleton.nodes[branch].position = junction->point;
  if (first_kept != branch) skeleton.nodes[branch].radius = skeleton.nodes[first_kept].radius;
}

/// Whether any node that a line of the junction is fitted through has moved. Where none has,
/// a new fit would only say what place_branch_nodes said from the same barycenters, after the
/// nodes that placing dropped and the steps since (on the sparse TreePointCloud scans, where few
/// arcs fit, refitting every branch node anyway moved them by noise, up to 0.07 r worse).
bool fits_a_moved_node(const Junction& junction, const std::vector<bool>& moved) {
  auto has_moved = [&moved](std::size_t node) { return node < moved.size() && moved[node]; };
  if (std::any_of(junction.window.begin(), junction.window.end(), has_moved)) return true;
  return std::any_of(junction.children.begin(), junction.children.end(), [&](const ChildFit& c) {
    return std::any_of(c.fitted.begin(), c.fitted.end(), has_moved);
  });
}

// How far from a re-placed branch node, in its radii along each of its runs, the first node on
// its arc's axis is looked for (reposition_branch_nodes). On the suite: 2 radii took the mean
// of means 0.068 -> 0.067 r, 3 to 0.066 r, 5 to 0.065 r, 8 to 0.064 r, but from 8 the sparse
// TreePointCloud scans, where arcs are few and far apart, lost up to 0.007 r.
constexpr double kStraightenRadii = 5.0;

/// Moves the nodes of `run` (nodes leaving `branch`, nearest first, within kStraightenRadii of
/// its radius along the curve) that come before its first moved node onto the segment from the
/// branch node to that node. Those nodes are the merged rings, scraps of the crotch and unfitted
/// arcs between the junction and the first axis point: on a one-sided tree they stood up to a
/// radius off the axes.
void straighten_to_first_moved(Skeleton& skeleton, std::size_t branch,
                               const std::vector<std::size_t>& run,
                               const std::vector<bool>& moved) {
  const auto first = static_cast<std::size_t>(
      std::find_if(run.begin(), run.end(),
                   [&moved](std::size_t node) { return node < moved.size() && moved[node]; }) -
      run.begin());
  if (first == 0 || first == run.size()) return;
  const Vec3 from = skeleton.nodes[branch].position;
  const Vec3 along = skeleton.nodes[run[first]].position - from;
  const double length_squared = dot(along, along);
  if (!(length_squared > 0.0)) return;
  for (std::size_t k = 0; k < first; ++k) {
    Vec3& position = skeleton.nodes[run[k]].position;
    const double t = std::clamp(dot(position - from, along) / length_squared, 0.0, 1.0);
    position = from + along * t;
  }
}

/// The branch nodes with a parent, in node order.
std::vector<std::size_t> inner_branch_nodes(const Skeleton& skeleton,
                                            const detail::SkeletonChildren& kids) {
  std::vector<std::size_t> branches;
  for (std::size_t b = 0; b < skeleton.size(); ++b) {
    if (kids.count(b) >= 2 && skeleton.nodes[b].parent >= 0) branches.push_back(b);
  }
  return branches;
}

}  // namespace

std::vector<std::int32_t> place_branch_nodes(Skeleton& skeleton) {
  std::vector<std::int32_t> remap =
      keep_nodes(skeleton, collapse_cascades(skeleton, kCascadeFactor));
  std::vector<bool> keep(skeleton.size(), true);
  const detail::SkeletonChildren kids(skeleton);
  for (const std::size_t b : inner_branch_nodes(skeleton, kids)) place_one(skeleton, kids, b, keep);
  remap = compose_node_maps(remap, keep_nodes(skeleton, keep));
  // Placed junctions can come closer than the raw splits were (two splits of one junction seen
  // from different sides of a merged zone).
  return compose_node_maps(remap,
                           keep_nodes(skeleton, collapse_cascades(skeleton, kCascadeFactor)));
}

void reposition_branch_nodes(Skeleton& skeleton, const std::vector<bool>& moved) {
  const detail::SkeletonChildren kids(skeleton);
  std::vector<std::size_t> placed;
  for (const std::size_t b : inner_branch_nodes(skeleton, kids)) {
    const std::optional<Junction> junction = fit_junction(skeleton, kids, b);
    if (junction && fits_a_moved_node(*junction, moved)) {
      skeleton.nodes[b].position = junction->point;
      placed.push_back(b);
    }
  }
  // After every branch node has moved, so that each segment runs between final points.
  std::vector<std::size_t> chain;
  std::vector<double> arc;
  for (const std::size_t b : placed) {
    const double reach = kStraightenRadii * skeleton.nodes[b].radius;
    for (const std::uint32_t child : kids.of(b))
      straighten_to_first_moved(skeleton, b, child_run(skeleton, kids, b, child, reach), moved);
    parent_run(skeleton, kids, b, chain, arc);
    chain.resize(
        static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), reach) - arc.begin()));
    straighten_to_first_moved(skeleton, b, chain, moved);
  }
}

}  // namespace geoskel
