#include "support/centerline_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "support/segment_index.hpp"

namespace geoskel::test {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// Sampling step along both curves, as a fraction of the truth's local radius.
constexpr double sample_step_in_radii = 0.1;

/// A point standing for a piece of curve of the given length.
struct WeightedSample {
  Vec3 position;
  double weight;
};

bool has_valid_parent(const Skeleton& skeleton, std::size_t i) {
  const std::int32_t parent = skeleton.nodes[i].parent;
  return parent >= 0 && static_cast<std::size_t>(parent) < skeleton.size() &&
         static_cast<std::size_t>(parent) != i;
}

std::vector<RadiusSegment> truth_segments(const Centerline& truth) {
  std::vector<RadiusSegment> segments;
  for (const auto& node : truth.nodes) {
    if (node.parent < 0) continue;
    const auto& parent = truth.nodes[static_cast<std::size_t>(node.parent)];
    segments.push_back({parent.position, node.position, parent.radius, node.radius});
  }
  if (segments.empty()) {  // a truth of lone vertices: points with a radius
    for (const auto& node : truth.nodes) {
      segments.push_back({node.position, node.position, node.radius, node.radius});
    }
  }
  return segments;
}

/// Edges of the skeleton, plus a point segment for every lone node. The radii carry the truth's
/// radius nearest to each node: the scale that sets the sampling step along the edge.
std::vector<RadiusSegment> skeleton_segments(const Skeleton& skeleton,
                                             const std::vector<std::size_t>& degrees,
                                             const std::vector<double>& truth_radius_near) {
  std::vector<RadiusSegment> segments;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const Vec3 p = skeleton.nodes[i].position;
    if (has_valid_parent(skeleton, i)) {
      const auto parent = static_cast<std::size_t>(skeleton.nodes[i].parent);
      segments.push_back(
          {skeleton.nodes[parent].position, p, truth_radius_near[parent], truth_radius_near[i]});
    } else if (degrees[i] == 0) {
      segments.push_back({p, p, truth_radius_near[i], truth_radius_near[i]});
    }
  }
  return segments;
}

/// Midpoints of pieces of length <= sample_step_in_radii x the smaller end radius along every
/// segment (fallback_step where that radius is unusable), weighted by the piece length; a point
/// segment gives one sample weighing one step.
std::vector<WeightedSample> sample_segments(const std::vector<RadiusSegment>& segments,
                                            double fallback_step) {
  std::vector<WeightedSample> samples;
  for (const auto& s : segments) {
    const double local = sample_step_in_radii * std::min(s.radius_a, s.radius_b);
    const double step = local > 0.0 && std::isfinite(local) ? local : fallback_step;
    const double length = distance(s.a, s.b);
    if (!(length > 0.0) || !std::isfinite(length)) {
      samples.push_back({s.a, step});
      continue;
    }
    const double pieces = std::clamp(std::ceil(length / step), 1.0, 1e5);
    const auto count = static_cast<std::size_t>(pieces);
    for (std::size_t k = 0; k < count; ++k) {
      const double t = (static_cast<double>(k) + 0.5) / pieces;
      samples.push_back({lerp(s.a, s.b, t), length / pieces});
    }
  }
  return samples;
}

double relative_distance_to_truth(const SegmentIndex& truth, Vec3 p) {
  const NearestOnSegment nearest = truth.nearest(p);
  if (nearest.segment == BoxGrid::npos) return infinity;
  return nearest.distance / nearest.radius;
}

/// Smallest value whose cumulative weight reaches `share` of the total.
double weighted_quantile(std::vector<std::pair<double, double>> values_and_weights, double share) {
  if (values_and_weights.empty()) return infinity;
  std::sort(values_and_weights.begin(), values_and_weights.end());
  double total = 0.0;
  for (const auto& [value, weight] : values_and_weights) total += weight;
  double cumulative = 0.0;
  for (const auto& [value, weight] : values_and_weights) {
    cumulative += weight;
    if (cumulative >= share * total) return value;
  }
  return values_and_weights.back().first;
}

void score_distances(const std::vector<WeightedSample>& samples,
                     const std::vector<double>& node_distances, const SegmentIndex& truth,
                     SkeletonScore& score) {
  std::vector<std::pair<double, double>> distances;
  distances.reserve(samples.size());
  double weighted_sum = 0.0;
  double total_weight = 0.0;
  double spurious_weight = 0.0;
  double largest = 0.0;
  for (const auto& sample : samples) {
    const double d = relative_distance_to_truth(truth, sample.position);
    distances.emplace_back(d, sample.weight);
    weighted_sum += d * sample.weight;
    total_weight += sample.weight;
    if (d > 1.5) spurious_weight += sample.weight;
    largest = std::max(largest, d);
  }
  for (const double d : node_distances) largest = std::max(largest, d);
  score.mean_distance_r = weighted_sum / total_weight;
  score.p95_distance_r = weighted_quantile(std::move(distances), 0.95);
  score.max_distance_r = largest;
  score.spurious_share = spurious_weight / total_weight;
}

double coverage_of(const std::vector<RadiusSegment>& truth, const SegmentIndex& skeleton,
                   double fallback_step) {
  double covered = 0.0;
  double total = 0.0;
  std::vector<RadiusSegment> one(1);
  for (const auto& segment : truth) {
    one[0] = segment;
    for (const auto& sample : sample_segments(one, fallback_step)) {
      const double t = closest_parameter(segment.a, segment.b, sample.position);
      const double radius = segment.radius_a + (segment.radius_b - segment.radius_a) * t;
      if (skeleton.nearest(sample.position).distance <= radius) covered += sample.weight;
      total += sample.weight;
    }
  }
  return total > 0.0 ? covered / total : 0.0;
}

double branch_position_error(const Skeleton& skeleton, const std::vector<std::size_t>& degrees,
                             const Centerline& truth) {
  const auto truth_degrees = centerline_degrees(truth);
  std::vector<Vec3> skeleton_branches;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (degrees[i] >= 3) skeleton_branches.push_back(skeleton.nodes[i].position);
  }
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t v = 0; v < truth.nodes.size(); ++v) {
    if (truth_degrees[v] < 3) continue;
    double nearest = infinity;
    for (const Vec3 p : skeleton_branches) {
      nearest = std::min(nearest, distance(p, truth.nodes[v].position));
    }
    sum += nearest / truth.nodes[v].radius;
    ++count;
  }
  return count == 0 ? 0.0 : sum / static_cast<double>(count);
}

double radius_error_of(const Skeleton& skeleton, const std::vector<double>& truth_radius_near) {
  double sum = 0.0;
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const double truth_radius = truth_radius_near[i];
    sum += truth_radius > 0.0 ? std::abs(skeleton.nodes[i].radius - truth_radius) / truth_radius
                              : infinity;
  }
  return sum / static_cast<double>(skeleton.size());
}

void validate(const Centerline& truth) {
  if (truth.nodes.empty()) throw std::invalid_argument("score_skeleton: empty truth");
  for (const auto& node : truth.nodes) {
    if (!(node.radius > 0.0)) {
      throw std::invalid_argument("score_skeleton: truth radii must be positive");
    }
  }
}

}  // namespace

std::vector<std::size_t> skeleton_degrees(const Skeleton& skeleton) {
  std::vector<std::size_t> degrees(skeleton.size(), 0);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    if (!has_valid_parent(skeleton, i)) continue;
    ++degrees[i];
    ++degrees[static_cast<std::size_t>(skeleton.nodes[i].parent)];
  }
  return degrees;
}

SkeletonScore score_skeleton(const Skeleton& skeleton, const Centerline& truth) {
  validate(truth);
  SkeletonScore score;
  score.truth_branch_nodes = truth_branch_node_count(truth);
  score.truth_endpoints = truth_endpoint_count(truth);
  if (skeleton.empty()) {
    score.mean_distance_r = score.p95_distance_r = score.max_distance_r = infinity;
    score.branch_position_error_r = score.truth_branch_nodes > 0 ? infinity : 0.0;
    score.radius_error = infinity;
    return score;
  }

  double smallest_radius = infinity;
  double radius_sum = 0.0;
  for (const auto& node : truth.nodes) {
    smallest_radius = std::min(smallest_radius, node.radius);
    radius_sum += node.radius;
  }
  const double fallback_step = sample_step_in_radii * smallest_radius;
  // Cells of half a typical radius: the queries of a fair skeleton land within a radius.
  const double cell = 0.5 * radius_sum / static_cast<double>(truth.nodes.size());
  const SegmentIndex truth_index(truth_segments(truth), cell);

  std::vector<double> node_distances(skeleton.size());
  std::vector<double> truth_radius_near(skeleton.size());
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const NearestOnSegment nearest = truth_index.nearest(skeleton.nodes[i].position);
    const bool found = nearest.segment != BoxGrid::npos;
    node_distances[i] = found ? nearest.distance / nearest.radius : infinity;
    truth_radius_near[i] = found ? nearest.radius : 0.0;
  }

  const auto degrees = skeleton_degrees(skeleton);
  const SegmentIndex skeleton_index(skeleton_segments(skeleton, degrees, truth_radius_near), cell);
  score_distances(sample_segments(skeleton_index.segments(), fallback_step), node_distances,
                  truth_index, score);
  score.coverage = coverage_of(truth_index.segments(), skeleton_index, fallback_step);
  for (const std::size_t d : degrees) {
    if (d >= 3) ++score.branch_nodes;
    if (d <= 1) ++score.endpoints;
  }
  score.branch_position_error_r = branch_position_error(skeleton, degrees, truth);
  score.radius_error = radius_error_of(skeleton, truth_radius_near);
  return score;
}

std::string format_score(const SkeletonScore& s) {
  char line[320];
  std::snprintf(line, sizeof line,
                "mean %.3gr p95 %.3gr max %.3gr coverage %.1f%% spurious %.1f%% branches %zu/%zu "
                "ends %zu/%zu branch-err %.3gr radius-err %.1f%%",
                s.mean_distance_r, s.p95_distance_r, s.max_distance_r, 100.0 * s.coverage,
                100.0 * s.spurious_share, s.branch_nodes, s.truth_branch_nodes, s.endpoints,
                s.truth_endpoints, s.branch_position_error_r, 100.0 * s.radius_error);
  return line;
}

}  // namespace geoskel::test
