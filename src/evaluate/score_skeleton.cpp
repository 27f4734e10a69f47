#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "evaluate/curve_samples.hpp"
#include "evaluate/segment_index.hpp"
#include "geoskel/error.hpp"
#include "geoskel/evaluate.hpp"

namespace geoskel {
namespace {

using evaluate::BoxGrid;
using evaluate::NearestOnSegment;
using evaluate::RadiusSegment;
using evaluate::SegmentIndex;
using evaluate::WeightedSample;

constexpr double infinity = std::numeric_limits<double>::infinity();

bool has_valid_parent(const Skeleton& skeleton, std::size_t i) {
  const std::int32_t parent = skeleton.nodes[i].parent;
  return parent >= 0 && static_cast<std::size_t>(parent) < skeleton.size() &&
         static_cast<std::size_t>(parent) != i;
}

/// Degree of every node in the undirected graph: children + (valid parent).
std::vector<std::size_t> degrees_of(const Skeleton& skeleton) {
  std::vector<std::size_t> degrees(skeleton.size(), 0);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (!has_valid_parent(skeleton, i)) continue;
    ++degrees[i];
    ++degrees[static_cast<std::size_t>(skeleton.nodes[i].parent)];
  }
  return degrees;
}

bool usable_radius(double r) { return r > 0.0 && std::isfinite(r); }

/// The reference's radii per node: the scale of every distance, and its own radii (the
/// measurement radius_error compares with; empty when it has none).
struct ReferenceRadii {
  std::vector<double> scale;
  std::vector<double> own;
  bool in_reference_radii = true;
};

/// Its own radii, nodes without one filled with the median of the others: a reference with a
/// few unknown radii (an SWC with zeros at the tips) still scores in radii everywhere.
std::vector<double> own_radii(const Skeleton& reference) {
  std::vector<double> known;
  for (const auto& node : reference.nodes) {
    if (usable_radius(node.radius)) known.push_back(node.radius);
  }
  if (known.empty()) return {};
  const auto middle = known.begin() + static_cast<std::ptrdiff_t>(known.size() / 2);
  std::nth_element(known.begin(), middle, known.end());
  std::vector<double> radii;
  radii.reserve(reference.size());
  for (const auto& node : reference.nodes) {
    radii.push_back(usable_radius(node.radius) ? node.radius : *middle);
  }
  return radii;
}

ReferenceRadii resolve_radii(const Skeleton& reference, const ScoreOptions& options) {
  ReferenceRadii radii;
  radii.own = own_radii(reference);
  if (options.reference_radius > 0.0) {
    radii.scale.assign(reference.size(), options.reference_radius);
  } else if (!radii.own.empty()) {
    radii.scale = radii.own;
  } else {
    radii.scale.assign(reference.size(), 1.0);  // cloud units
    radii.in_reference_radii = false;
  }
  return radii;
}

void validate(const Skeleton& reference, const ScoreOptions& options) {
  if (reference.empty()) {
    throw Error(ErrorKind::kBadGeometry, "score_skeleton: the reference skeleton is empty");
  }
  for (const auto& node : reference.nodes) {
    if (!is_finite(node.position)) {
      throw Error(ErrorKind::kBadGeometry,
                  "score_skeleton: the reference has a non-finite node position");
    }
  }
  if (!(options.reference_radius >= 0.0) || !std::isfinite(options.reference_radius)) {
    throw Error(ErrorKind::kBadParams, "score_skeleton: reference_radius must be finite and >= 0");
  }
}

/// The reference's edges with the scale radius at each end, and for each edge its child node
/// (the parent is the child's parent). A reference of lone nodes gives point segments.
struct ReferenceSegments {
  std::vector<RadiusSegment> segments;
  std::vector<std::size_t> child;
};

ReferenceSegments reference_segments(const Skeleton& reference, const std::vector<double>& scale) {
  ReferenceSegments out;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    if (!has_valid_parent(reference, i)) continue;
    const auto p = static_cast<std::size_t>(reference.nodes[i].parent);
    out.segments.push_back(
        {reference.nodes[p].position, reference.nodes[i].position, scale[p], scale[i]});
    out.child.push_back(i);
  }
  if (out.segments.empty()) {
    for (std::size_t i = 0; i < reference.size(); ++i) {
      const Vec3 p = reference.nodes[i].position;
      out.segments.push_back({p, p, scale[i], scale[i]});
      out.child.push_back(i);
    }
  }
  return out;
}

/// Edges of the skeleton, plus a point segment for every lone node. The radii carry the
/// reference's radius nearest to each node: the scale that sets the sampling step along the edge.
std::vector<RadiusSegment> skeleton_segments(const Skeleton& skeleton,
                                             const std::vector<std::size_t>& degrees,
                                             const std::vector<double>& radius_near) {
  std::vector<RadiusSegment> segments;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const Vec3 p = skeleton.nodes[i].position;
    if (has_valid_parent(skeleton, i)) {
      const auto parent = static_cast<std::size_t>(skeleton.nodes[i].parent);
      segments.push_back({skeleton.nodes[parent].position, p, radius_near[parent], radius_near[i]});
    } else if (degrees[i] == 0) {
      segments.push_back({p, p, radius_near[i], radius_near[i]});
    }
  }
  return segments;
}

double relative_distance(const SegmentIndex& reference, Vec3 p) {
  const NearestOnSegment nearest = reference.nearest(p);
  if (nearest.segment == BoxGrid::npos) return infinity;
  return nearest.distance / nearest.radius;
}

void score_distances(const std::vector<WeightedSample>& samples,
                     const std::vector<double>& node_distances, const SegmentIndex& reference,
                     SkeletonScore& score) {
  std::vector<std::pair<double, double>> distances;
  distances.reserve(samples.size());
  double weighted_sum = 0.0;
  double total_weight = 0.0;
  double spurious_weight = 0.0;
  double largest = 0.0;
  for (const auto& sample : samples) {
    const double d = relative_distance(reference, sample.position);
    distances.emplace_back(d, sample.weight);
    weighted_sum += d * sample.weight;
    total_weight += sample.weight;
    if (d > 1.5) spurious_weight += sample.weight;
    largest = std::max(largest, d);
  }
  for (const double d : node_distances) largest = std::max(largest, d);
  score.mean_distance_r = weighted_sum / total_weight;
  score.p95_distance_r = evaluate::weighted_quantile(std::move(distances), 0.95);
  score.max_distance_r = largest;
  score.spurious_share = spurious_weight / total_weight;
}

double coverage_of(const std::vector<RadiusSegment>& reference, const SegmentIndex& skeleton,
                   double fallback_step) {
  double covered = 0.0;
  double total = 0.0;
  std::vector<RadiusSegment> one(1);
  for (const auto& segment : reference) {
    one[0] = segment;
    for (const auto& sample : evaluate::sample_segments(one, fallback_step)) {
      const double t = evaluate::closest_parameter(segment.a, segment.b, sample.position);
      const double radius = segment.radius_a + (segment.radius_b - segment.radius_a) * t;
      if (skeleton.nearest(sample.position).distance <= radius) covered += sample.weight;
      total += sample.weight;
    }
  }
  return total > 0.0 ? covered / total : 0.0;
}

double branch_position_error(const Skeleton& skeleton, const std::vector<std::size_t>& degrees,
                             const Skeleton& reference,
                             const std::vector<std::size_t>& reference_degrees,
                             const std::vector<double>& scale) {
  std::vector<Vec3> skeleton_branches;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (degrees[i] >= 3) skeleton_branches.push_back(skeleton.nodes[i].position);
  }
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t v = 0; v < reference.size(); ++v) {
    if (reference_degrees[v] < 3) continue;
    double nearest = infinity;
    for (const Vec3 p : skeleton_branches) {
      nearest = std::min(nearest, distance(p, reference.nodes[v].position));
    }
    sum += nearest / scale[v];
    ++count;
  }
  return count == 0 ? 0.0 : sum / static_cast<double>(count);
}

/// The reference's own radius at the nearest point of each skeleton node.
double radius_error_of(const Skeleton& skeleton, const std::vector<double>& own_radius_near) {
  double sum = 0.0;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const double truth = own_radius_near[i];
    sum += truth > 0.0 ? std::abs(skeleton.nodes[i].radius - truth) / truth : infinity;
  }
  return sum / static_cast<double>(skeleton.size());
}

void count_topology(const std::vector<std::size_t>& degrees, std::size_t& branches,
                    std::size_t& ends, bool lone_is_end) {
  for (const std::size_t d : degrees) {
    if (d >= 3) ++branches;
    if (d == 1 || (lone_is_end && d == 0)) ++ends;
  }
}

}  // namespace

SkeletonScore score_skeleton(const Skeleton& skeleton, const Skeleton& reference,
                             const ScoreOptions& options) {
  validate(reference, options);
  const ReferenceRadii radii = resolve_radii(reference, options);
  const auto reference_degrees = degrees_of(reference);
  SkeletonScore score;
  score.in_reference_radii = radii.in_reference_radii;
  count_topology(reference_degrees, score.truth_branch_nodes, score.truth_endpoints, false);
  if (skeleton.empty()) {
    score.mean_distance_r = score.p95_distance_r = score.max_distance_r = infinity;
    score.branch_position_error_r = score.truth_branch_nodes > 0 ? infinity : 0.0;
    score.radius_error = radii.own.empty() ? std::nan("") : infinity;
    return score;
  }

  const double smallest = *std::min_element(radii.scale.begin(), radii.scale.end());
  double radius_sum = 0.0;
  for (const double r : radii.scale) radius_sum += r;
  const double fallback_step = evaluate::kSampleStepInRadii * smallest;
  // Cells of half a typical radius: the queries of a fair skeleton land within a radius.
  const double cell = 0.5 * radius_sum / static_cast<double>(reference.size());
  ReferenceSegments pieces = reference_segments(reference, radii.scale);
  const std::vector<std::size_t> piece_child = std::move(pieces.child);
  const SegmentIndex reference_index(std::move(pieces.segments), cell);

  std::vector<double> node_distances(skeleton.size());
  std::vector<double> scale_near(skeleton.size());
  std::vector<double> own_near(skeleton.size(), 0.0);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const NearestOnSegment nearest = reference_index.nearest(skeleton.nodes[i].position);
    const bool found = nearest.segment != BoxGrid::npos;
    node_distances[i] = found ? nearest.distance / nearest.radius : infinity;
    scale_near[i] = found ? nearest.radius : 0.0;
    if (found && !radii.own.empty()) {
      const std::size_t child = piece_child[nearest.segment];
      const std::int32_t parent = reference.nodes[child].parent;
      const double at_parent = has_valid_parent(reference, child)
                                   ? radii.own[static_cast<std::size_t>(parent)]
                                   : radii.own[child];
      own_near[i] = at_parent + (radii.own[child] - at_parent) * nearest.t;
    }
  }

  const auto degrees = degrees_of(skeleton);
  const SegmentIndex skeleton_index(skeleton_segments(skeleton, degrees, scale_near), cell);
  score_distances(evaluate::sample_segments(skeleton_index.segments(), fallback_step),
                  node_distances, reference_index, score);
  score.coverage = coverage_of(reference_index.segments(), skeleton_index, fallback_step);
  count_topology(degrees, score.branch_nodes, score.endpoints, true);
  score.branch_position_error_r =
      branch_position_error(skeleton, degrees, reference, reference_degrees, radii.scale);
  score.radius_error = radii.own.empty() ? std::nan("") : radius_error_of(skeleton, own_near);
  return score;
}

}  // namespace geoskel
