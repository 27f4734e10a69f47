// Distance from every input point to the skeleton's tube surface, in local radii.

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "detail/median.hpp"
#include "evaluate/box_grid.hpp"
#include "evaluate/segment_index.hpp"
#include "geoskel/error.hpp"
#include "geoskel/fit_score.hpp"
#include "measure/fit_distances_at.hpp"
#include "measure/usable_radii.hpp"

namespace geoskel {
namespace {

using evaluate::Box;
using evaluate::BoxGrid;
using evaluate::distance_to_segment;
using evaluate::RadiusSegment;

/// The frusta of the model: one per edge, and a ball (a point segment) per lone node.
struct Model {
  std::vector<RadiusSegment> segments;
  /// segment_of_node[i]: the segment from node i's parent to node i, npos for a root (which
  /// has a ball segment only when it is a lone node).
  std::vector<std::uint32_t> segment_of_node;
};

Model model_segments(const Skeleton& skeleton, const std::vector<double>& radii) {
  Model model;
  model.segment_of_node.assign(skeleton.size(), BoxGrid::npos);
  std::vector<bool> has_edge(skeleton.size(), false);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    if (parent < 0 || static_cast<std::size_t>(parent) >= skeleton.size() ||
        static_cast<std::size_t>(parent) == i)
      continue;
    const auto p = static_cast<std::size_t>(parent);
    model.segment_of_node[i] = static_cast<std::uint32_t>(model.segments.size());
    model.segments.push_back(
        {skeleton.nodes[p].position, skeleton.nodes[i].position, radii[p], radii[i]});
    has_edge[i] = has_edge[p] = true;
  }
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (has_edge[i]) continue;
    const Vec3 p = skeleton.nodes[i].position;
    model.segments.push_back({p, p, radii[i], radii[i]});
  }
  return model;
}

/// Consecutive segments of one chain of the skeleton (a path through nodes with one child),
/// and a capsule around their chord that holds all their balls: no point of the span is nearer
/// to p than distance(p, chord) - reach. Levels grow finer with the point count (the nodes per
/// radius of length grow with its square root), so a grid cell lists ever more segments. With
/// two levels of spans the grid lists runs of groups, a run is tested by its capsule, then its
/// groups by theirs, and only a group that could beat the best so far has its segments
/// evaluated: on the benchmark tree about 13 capsule tests and 3 groups opened per point at
/// both 1M and 3M points (the segments evaluated were about 70 per point at 1M and growing).
struct ChainSpan {
  std::uint32_t first = 0;  // a group: into GroupedModel::order; a run: into groups
  std::uint32_t end = 0;
  Vec3 chord_a;
  Vec3 chord_b;
  double reach = 0.0;  // farthest vertex from the chord + largest radius
};

struct GroupedModel {
  std::vector<std::uint32_t> order;  // segment ids, group by group
  std::vector<ChainSpan> groups;
  std::vector<ChainSpan> runs;
  std::vector<std::uint32_t> group_of_segment;
  std::vector<std::uint32_t> run_of_group;
};

/// The capsule of the segments order[first, end).
ChainSpan span_of(const Model& model, const std::vector<std::uint32_t>& order, std::uint32_t first,
                  std::uint32_t end) {
  ChainSpan span;
  span.chord_a = model.segments[order[first]].a;
  span.chord_b = model.segments[order[end - 1]].b;
  for (std::uint32_t k = first; k < end; ++k) {
    const RadiusSegment& s = model.segments[order[k]];
    const double off_chord = std::max(distance_to_segment(span.chord_a, span.chord_b, s.a),
                                      distance_to_segment(span.chord_a, span.chord_b, s.b));
    span.reach = std::max(span.reach, off_chord + std::max(s.radius_a, s.radius_b));
  }
  return span;
}

/// The segments of each chain, in chain order: from each node whose edge is not yet taken,
/// down through nodes with a single child. Lone balls are chains of one.
std::vector<std::vector<std::uint32_t>> chains_of(const Skeleton& skeleton, const Model& model) {
  const std::size_t count = skeleton.size();
  std::vector<std::uint32_t> child_count(count, 0);
  std::vector<std::uint32_t> only_child(count, BoxGrid::npos);
  for (std::size_t i = 0; i < count; ++i) {
    if (model.segment_of_node[i] == BoxGrid::npos) continue;
    const auto parent = static_cast<std::size_t>(skeleton.nodes[i].parent);
    ++child_count[parent];
    only_child[parent] = static_cast<std::uint32_t>(i);
  }
  std::vector<bool> taken(model.segments.size(), false);
  std::vector<std::vector<std::uint32_t>> chains;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t segment = model.segment_of_node[i];
    if (segment == BoxGrid::npos || taken[segment]) continue;
    std::vector<std::uint32_t>& chain = chains.emplace_back(1, segment);
    taken[segment] = true;
    for (std::size_t node = i; child_count[node] == 1;) {
      node = only_child[node];
      segment = model.segment_of_node[node];
      if (taken[segment]) break;  // a cycle in a malformed parent list
      chain.push_back(segment);
      taken[segment] = true;
    }
  }
  for (std::uint32_t segment = 0; segment < model.segments.size(); ++segment) {
    if (!taken[segment]) chains.emplace_back(1, segment);
  }
  return chains;
}

/// Each chain cut into groups of kGroupSize segments, and the groups into runs of
/// kGroupsPerRun.
GroupedModel group_segments(const Skeleton& skeleton, const Model& model) {
  constexpr std::size_t kGroupSize = 8;
  constexpr std::size_t kGroupsPerRun = 8;
  GroupedModel grouped;
  grouped.group_of_segment.assign(model.segments.size(), BoxGrid::npos);
  for (const std::vector<std::uint32_t>& chain : chains_of(skeleton, model)) {
    const auto chain_first = static_cast<std::uint32_t>(grouped.order.size());
    grouped.order.insert(grouped.order.end(), chain.begin(), chain.end());
    const auto chain_end = static_cast<std::uint32_t>(grouped.order.size());
    const auto first_group = static_cast<std::uint32_t>(grouped.groups.size());
    for (std::uint32_t first = chain_first; first < chain_end; first += kGroupSize) {
      const auto end = std::min<std::uint32_t>(first + kGroupSize, chain_end);
      ChainSpan group = span_of(model, grouped.order, first, end);
      group.first = first;
      group.end = end;
      for (std::uint32_t k = first; k < end; ++k) {
        grouped.group_of_segment[grouped.order[k]] =
            static_cast<std::uint32_t>(grouped.groups.size());
      }
      grouped.groups.push_back(group);
    }
    const auto end_group = static_cast<std::uint32_t>(grouped.groups.size());
    for (std::uint32_t first = first_group; first < end_group; first += kGroupsPerRun) {
      const auto end = std::min<std::uint32_t>(first + kGroupsPerRun, end_group);
      ChainSpan run =
          span_of(model, grouped.order, grouped.groups[first].first, grouped.groups[end - 1].end);
      run.first = first;
      run.end = end;
      grouped.run_of_group.insert(grouped.run_of_group.end(), end - first,
                                  static_cast<std::uint32_t>(grouped.runs.size()));
      grouped.runs.push_back(run);
    }
  }
  return grouped;
}

/// Each segment cut into pieces no longer than a cell or its radius, whichever is larger, each
/// piece's box grown by the larger radius at its ends: the box then holds every ball
/// B(q, r(t)) of the piece, which is what makes d - r(t) a valid distance for the grid's early
/// stop (see fit_distances). Pieces of a fat segment are as long as they are wide: cut at
/// the cell size instead, their boxes would overlap each other many times over, and a few
/// fat segments could list tens of millions of (cell, piece) pairs (a fuzzed case did).
/// The grid lists each piece under the segment's group (owner_of_segment).
BoxGrid frustum_grid(const std::vector<RadiusSegment>& segments,
                     const std::vector<std::uint32_t>& owner_of_segment, double cell) {
  std::vector<Box> boxes;
  std::vector<std::uint32_t> owners;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const RadiusSegment& s = segments[i];
    const double piece = std::max(cell, std::max(s.radius_a, s.radius_b));
    const double pieces = std::ceil(distance(s.a, s.b) / piece);
    const auto count = static_cast<std::size_t>(std::clamp(pieces, 1.0, 1e6));
    for (std::size_t k = 0; k < count; ++k) {
      const double t0 = static_cast<double>(k) / static_cast<double>(count);
      const double t1 = static_cast<double>(k + 1) / static_cast<double>(count);
      const Vec3 a = lerp(s.a, s.b, t0);
      const Vec3 b = lerp(s.a, s.b, t1);
      const double grow = std::max(s.radius_a + (s.radius_b - s.radius_a) * t0,
                                   s.radius_a + (s.radius_b - s.radius_a) * t1);
      const Vec3 g{grow, grow, grow};
      boxes.push_back({Vec3{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)} - g,
                       Vec3{std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)} + g});
      owners.push_back(owner_of_segment[i]);
    }
  }
  return BoxGrid(boxes, owners, cell);
}

/// The typical radius, but no finer than 1/2048 of the skeleton's extent: a degenerate skeleton
/// (radii at rounding level along a line of points) would otherwise be cut into 10^8 pieces.
double cell_size(const std::vector<RadiusSegment>& segments, double typical_radius) {
  Vec3 lo = segments.front().a;
  Vec3 hi = lo;
  for (const RadiusSegment& s : segments) {
    for (const Vec3 p : {s.a, s.b}) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  return std::max(typical_radius, norm(hi - lo) / 2048.0);
}

struct SurfaceDistance {
  double signed_distance;  // d - r(t), cloud units
  double radius;           // r(t)
};

/// A segment prepared for many queries: the division of the closest-point parameter is done
/// once here, not once per point and segment (the fit evaluates dozens per point).
struct Frustum {
  Vec3 a;
  Vec3 axis;                   // b - a
  double inverse_length2 = 0;  // 1 / |b - a|^2, 0 for a point segment
  double radius_a = 0;
  double radius_slope = 0;  // radius_b - radius_a

  explicit Frustum(const RadiusSegment& s)
      : a(s.a), axis(s.b - s.a), radius_a(s.radius_a), radius_slope(s.radius_b - s.radius_a) {
    const double length2 = dot(axis, axis);
    inverse_length2 = length2 > 0.0 ? 1.0 / length2 : 0.0;
  }

  SurfaceDistance to_surface(Vec3 p) const {
    const double t = std::clamp(dot(p - a, axis) * inverse_length2, 0.0, 1.0);
    const double radius = radius_a + radius_slope * t;
    return {norm(p - (a + axis * t)) - radius, radius};
  }
};

/// Rounding allowance for the capsule bound, which must never exceed a distance computed
/// another way: a billionth of the model's coordinate scale.
double bound_slack(const std::vector<RadiusSegment>& segments) {
  double scale = 0.0;
  for (const RadiusSegment& s : segments) {
    for (const Vec3 p : {s.a, s.b}) {
      scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    }
    scale = std::max({scale, s.radius_a, s.radius_b});
  }
  return 1e-9 * scale;
}

/// The segment nearest to one query point so far; ties go to the lower segment id, so the
/// answer does not depend on the order in which groups are opened.
struct NearestSegment {
  std::uint32_t segment = BoxGrid::npos;
  SurfaceDistance distance{std::numeric_limits<double>::infinity(), 0.0};

  void offer(std::uint32_t candidate, SurfaceDistance d) {
    if (d.signed_distance < distance.signed_distance ||
        (d.signed_distance == distance.signed_distance && candidate < segment)) {
      segment = candidate;
      distance = d;
    }
  }
};

/// Each capsule as a frustum of constant radius `reach`: its signed distance is the span's
/// lower bound.
std::vector<Frustum> capsules_of(const std::vector<ChainSpan>& spans) {
  std::vector<Frustum> capsules;
  capsules.reserve(spans.size());
  for (const ChainSpan& span : spans) {
    capsules.emplace_back(RadiusSegment{span.chord_a, span.chord_b, span.reach, span.reach});
  }
  return capsules;
}

/// The skeleton's tubes ready for queries: segments grouped along chains, the grid over the
/// runs of groups, and every span's capsule.
class TubeModel {
 public:
  TubeModel(const Skeleton& skeleton, const std::vector<double>& radii)
      : model_(model_segments(skeleton, radii)), grouped_(group_segments(skeleton, model_)) {
    const std::vector<RadiusSegment>& segments = model_.segments;
    std::vector<std::uint32_t> run_of_segment(segments.size());
    for (std::size_t i = 0; i < segments.size(); ++i) {
      run_of_segment[i] = grouped_.run_of_group[grouped_.group_of_segment[i]];
    }
    std::vector<double> sorted_radii = radii;
    grid_ = frustum_grid(segments, run_of_segment,
                         cell_size(segments, detail::median_in_place(sorted_radii)));
    slack_ = bound_slack(segments);
    frusta_.reserve(grouped_.order.size());
    for (const std::uint32_t segment : grouped_.order) frusta_.emplace_back(segments[segment]);
    group_capsules_ = capsules_of(grouped_.groups);
    run_capsules_ = capsules_of(grouped_.runs);
  }

  /// The group holding the edge into `node`, or npos.
  std::uint32_t group_of_node(std::int32_t node) const {
    if (node < 0 || static_cast<std::size_t>(node) >= model_.segment_of_node.size())
      return BoxGrid::npos;
    const std::uint32_t segment = model_.segment_of_node[static_cast<std::size_t>(node)];
    return segment == BoxGrid::npos ? BoxGrid::npos : grouped_.group_of_segment[segment];
  }

  /// Queries from one thread: it remembers which spans the current query has opened.
  class Search {
   public:
    explicit Search(const TubeModel& tubes)
        : tubes_(tubes),
          opened_group_(tubes.grouped_.groups.size(), kNever),
          opened_run_(tubes.grouped_.runs.size(), kNever) {}

    /// The segment nearest to p (query id: any number not used before by this Search), opening
    /// `seed_group` first when it is not npos.
    NearestSegment nearest(Vec3 p, std::int64_t query, std::uint32_t seed_group) {
      query_ = query;
      nearest_ = NearestSegment{};
      if (seed_group != BoxGrid::npos) open_group(seed_group, p);
      // The grid stops once no unvisited cell can hold anything nearer than the best distance
      // it has seen, which must be one that some segment achieves: each call answers the best
      // so far, after opening the run unless its capsule proves it farther. d - r(t) is never
      // below the Euclidean distance to a segment's boxes outside them (the ball B(q, r(t))
      // lies in them), and it is negative only inside them: then the point's own cell, which
      // the search visits first, lists the run, so no inside candidate is missed.
      tubes_.grid_.nearest(p, [this](std::uint32_t run, Vec3 q, double /*grid's best*/) {
        open_run(run, q);
        return nearest_.distance.signed_distance;
      });
      return nearest_;
    }

   private:
    static constexpr std::int64_t kNever = -1;

    /// A span that cannot hold anything nearer than the best so far is not opened.
    bool beyond_best(const Frustum& capsule, Vec3 q) const {
      return capsule.to_surface(q).signed_distance - tubes_.slack_ >
             nearest_.distance.signed_distance;
    }

    void open_run(std::uint32_t r, Vec3 q) {
      if (opened_run_[r] == query_ || beyond_best(tubes_.run_capsules_[r], q)) return;
      opened_run_[r] = query_;
      const ChainSpan& run = tubes_.grouped_.runs[r];
      for (std::uint32_t g = run.first; g < run.end; ++g) open_group(g, q);
    }

    void open_group(std::uint32_t g, Vec3 q) {
      if (opened_group_[g] == query_ || beyond_best(tubes_.group_capsules_[g], q)) return;
      opened_group_[g] = query_;
      // The group's nearest segment first, then one offer: fewer unpredictable branches.
      const ChainSpan& group = tubes_.grouped_.groups[g];
      std::uint32_t nearest_k = group.first;
      SurfaceDistance nearest_d = tubes_.frusta_[group.first].to_surface(q);
      for (std::uint32_t k = group.first + 1; k < group.end; ++k) {
        const SurfaceDistance d = tubes_.frusta_[k].to_surface(q);
        if (d.signed_distance < nearest_d.signed_distance) {
          nearest_d = d;
          nearest_k = k;
        }
      }
      nearest_.offer(tubes_.grouped_.order[nearest_k], nearest_d);
    }

    const TubeModel& tubes_;
    std::vector<std::int64_t> opened_group_;  // the last query that opened each group
    std::vector<std::int64_t> opened_run_;
    std::int64_t query_ = kNever;
    NearestSegment nearest_;
  };

 private:
  Model model_;
  GroupedModel grouped_;
  BoxGrid grid_;
  double slack_ = 0.0;
  std::vector<Frustum> frusta_;  // in group order
  std::vector<Frustum> group_capsules_;
  std::vector<Frustum> run_capsules_;
};

/// Scores the points index_of(0), ..., index_of(count - 1) of `cloud` into `out` (indexed as the
/// cloud); the others keep what `out` held.
template <class IndexOf>
void score_points(const PointCloud& cloud, const Skeleton& skeleton,
                  std::span<const std::int32_t> near_node, std::size_t count,
                  const IndexOf& index_of, std::vector<double>& out) {
  if (!near_node.empty() && near_node.size() != cloud.size()) {
    throw Error(ErrorKind::kBadParams, "fit_distances: one near node per point is needed");
  }
  if (skeleton.empty()) {
    throw Error(ErrorKind::kBadGeometry, "fit_distances: the skeleton is empty");
  }
  const TubeModel tubes(skeleton, detail::usable_radii(skeleton, "fit_distances"));
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel
  {
    TubeModel::Search search(tubes);
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < signed_count; ++k) {
      const std::size_t i = index_of(static_cast<std::size_t>(k));
      const Vec3 p = cloud.points[i];
      if (!is_finite(p)) continue;
      const std::uint32_t seed =
          near_node.empty() ? BoxGrid::npos : tubes.group_of_node(near_node[i]);
      const NearestSegment nearest = search.nearest(p, k, seed);
      if (nearest.segment == BoxGrid::npos) continue;
      out[i] = nearest.distance.signed_distance / nearest.distance.radius;
    }
  }
}

}  // namespace

std::vector<double> fit_distances(const PointCloud& cloud, const Skeleton& skeleton) {
  return fit_distances(cloud, skeleton, {});
}

std::vector<double> fit_distances(const PointCloud& cloud, const Skeleton& skeleton,
                                  std::span<const std::int32_t> near_node) {
  std::vector<double> out(cloud.size(), std::numeric_limits<double>::quiet_NaN());
  score_points(
      cloud, skeleton, near_node, cloud.size(), [](std::size_t k) { return k; }, out);
  return out;
}

namespace detail {

void fit_distances_at(const PointCloud& cloud, const Skeleton& skeleton,
                      std::span<const std::int32_t> near_node, std::span<const std::size_t> indices,
                      std::vector<double>& out) {
  score_points(
      cloud, skeleton, near_node, indices.size(), [indices](std::size_t k) { return indices[k]; },
      out);
}

}  // namespace detail

}  // namespace geoskel
