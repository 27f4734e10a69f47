#include "source_invariance.hpp"

#include <algorithm>
#include <limits>

#include "geoskel/evaluate.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel::bench {
namespace {

/// Three tips of the truth on different branches (first, middle and last degree-1 vertex in
/// index order), each pushed one radius outward onto the pole of its end cap, where the
/// nearest cloud point is the branch's extremity.
std::vector<Vec3> three_tip_poles(const test::Centerline& truth) {
  const auto degrees = test::centerline_degrees(truth);
  std::vector<std::size_t> tips;
  for (std::size_t v = 0; v < degrees.size(); ++v) {
    if (degrees[v] == 1) tips.push_back(v);
  }
  std::vector<Vec3> poles;
  for (const std::size_t pick : {std::size_t{0}, tips.size() / 2, tips.size() - 1}) {
    const std::size_t tip = tips[pick];
    const auto& node = truth.nodes[tip];
    // The neighbour: the parent, or for a root tip its only child.
    std::size_t neighbour = tip;
    if (node.parent >= 0) neighbour = static_cast<std::size_t>(node.parent);
    for (std::size_t v = 0; v < truth.nodes.size() && neighbour == tip; ++v) {
      if (truth.nodes[v].parent == static_cast<int>(tip)) neighbour = v;
    }
    const Vec3 out = node.position - truth.nodes[neighbour].position;
    poles.push_back(node.position + out * (node.radius / norm(out)));
  }
  return poles;
}

/// The skeleton as a reference whose radii are the truth's radius nearest to each node, so
/// the distance between two runs reads in the shape's local radius.
Skeleton with_truth_radii(Skeleton skeleton, const test::Centerline& truth) {
  for (auto& node : skeleton.nodes) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : truth.nodes) {
      const double d = distance(node.position, t.position);
      if (d < best) {
        best = d;
        node.radius = t.radius;
      }
    }
  }
  return skeleton;
}

std::string topology_of(const SkeletonScore& s) {
  return std::to_string(s.branch_nodes) + "/" + std::to_string(s.endpoints);
}

std::vector<std::string> row_for(const SuiteShape& shape, const PointCloud& cloud,
                                 const std::vector<Vec3>& poles, const Configuration& config) {
  std::vector<Skeleton> runs;
  double seconds = 0.0;
  for (const Vec3 pole : poles) {
    Params params = config.params;
    params.source.kind = SourceSpec::Kind::kCoordinate;
    params.source.coordinate = pole;
    TimedSkeleton run = extract_timed(cloud, params);
    seconds += run.seconds;
    runs.push_back(std::move(run.skeleton));
  }
  double largest = 0.0;
  std::string topology;
  bool agree = true;
  std::string first_topology;
  for (std::size_t a = 0; a < runs.size(); ++a) {
    const SkeletonScore own = score_skeleton(runs[a], test::to_skeleton(shape.truth));
    const std::string t = topology_of(own);
    topology += (a == 0 ? "" : ", ") + t;
    if (a == 0) first_topology = t;
    agree = agree && t == first_topology;
    for (std::size_t b = 0; b < runs.size(); ++b) {
      if (a == b || runs[a].empty() || runs[b].empty()) continue;
      const SkeletonScore s = score_skeleton(runs[b], with_truth_radii(runs[a], shape.truth));
      largest = std::max(largest, s.mean_distance_r);
    }
  }
  const bool pass = agree && largest <= 0.25;
  return {shape.name,
          config.name,
          format_cell("%.3f", largest),
          topology,
          agree ? "yes" : "no",
          pass ? "pass" : "FAIL",
          format_cell("%.2f", seconds)};
}

}  // namespace

TextTable source_invariance_table(const std::vector<SuiteShape>& shapes,
                                  const std::vector<Configuration>& configurations, bool quick) {
  TextTable table;
  table.title = "Source invariance (three sources at tips of different branches)";
  table.header = {"shape",  "config", "max pair mean r", "branch/ends per run", "topology same",
                  "target", "s"};
  for (const auto& shape : shapes) {
    test::SampleOptions options;
    options.point_count = quick ? 10000 : 20000;
    options.seed = 77;
    const PointCloud cloud = test::sample_tube_surface(shape.truth, options);
    const auto poles = three_tip_poles(shape.truth);
    for (const auto& config : configurations) {
      table.rows.push_back(row_for(shape, cloud, poles, config));
    }
  }
  table.notes.push_back(
      "Each run starts at the cloud point nearest to the pole of one truth tip (first, middle "
      "and last tip by index). Distance: mean distance of one run to another, scored with "
      "score_skeleton against the other run with the truth's local radius on its nodes; the "
      "largest over the six ordered pairs. Target: <= 0.25 r and the same topology.");
  return table;
}

}  // namespace geoskel::bench
