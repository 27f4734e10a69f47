// The source point x_s of every component (paper §3): the paper's farthest-point heuristic, a
// given point, or an extreme coordinate.

#include <string>

#include "geoskel/error.hpp"
#include "geoskel/geodesic_field.hpp"
#include "geoskel/source.hpp"

namespace geoskel {
namespace {

std::vector<std::uint32_t> first_vertex_per_component(const GraphComponents& components) {
  std::vector<std::uint32_t> first(components.count(), kNoVertex);
  for (std::size_t v = 0; v < components.label.size(); ++v) {
    std::uint32_t& slot = first[components.label[v]];
    if (slot == kNoVertex) slot = static_cast<std::uint32_t>(v);
  }
  return first;
}

double coordinate(const Vec3& p, int axis) { return axis == 0 ? p.x : (axis == 1 ? p.y : p.z); }

std::vector<std::uint32_t> extreme_per_component(const PointCloud& cloud,
                                                 const GraphComponents& components, int axis,
                                                 bool highest) {
  std::vector<std::uint32_t> best = first_vertex_per_component(components);
  for (std::size_t v = 0; v < cloud.size(); ++v) {
    std::uint32_t& slot = best[components.label[v]];
    const double value = coordinate(cloud.points[v], axis);
    const double current = coordinate(cloud.points[slot], axis);
    if (highest ? value > current : value < current) slot = static_cast<std::uint32_t>(v);
  }
  return best;
}

std::uint32_t nearest_point(const PointCloud& cloud, const Vec3& target) {
  std::uint32_t best = 0;
  double best_d2 = dot(cloud.points[0] - target, cloud.points[0] - target);
  for (std::size_t v = 1; v < cloud.size(); ++v) {
    const Vec3 delta = cloud.points[v] - target;
    const double d2 = dot(delta, delta);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<std::uint32_t>(v);
    }
  }
  return best;
}

}  // namespace

std::vector<std::uint32_t> choose_sources(const PointCloud& cloud, const NeighborhoodGraph& graph,
                                          const GraphComponents& components,
                                          const SourceSpec& spec) {
  if (spec.kind == SourceSpec::Kind::kExtreme) {
    return extreme_per_component(cloud, components, spec.axis, spec.highest);
  }
  std::uint32_t fixed = kNoVertex;
  if (spec.kind == SourceSpec::Kind::kIndex) {
    if (spec.index >= cloud.size()) {
      throw Error(ErrorKind::kBadParams, "--source " + std::to_string(spec.index) +
                                             " is out of range: the cloud has " +
                                             std::to_string(cloud.size()) + " points");
    }
    fixed = spec.index;
  } else if (spec.kind == SourceSpec::Kind::kCoordinate) {
    fixed = nearest_point(cloud, spec.coordinate);
  }
  // A given point fixes its own component's source; the others (if any) take the paper's
  // heuristic: x_0 is the first point, x_s the farthest from it in the graph. That costs a
  // whole Dijkstra run, so it is skipped when the given point settles every component.
  if (fixed != kNoVertex && components.count() == 1) return {fixed};
  std::vector<std::uint32_t> sources =
      compute_geodesic_field(graph, first_vertex_per_component(components)).farthest;
  if (fixed != kNoVertex) sources[components.label[fixed]] = fixed;
  return sources;
}

}  // namespace geoskel
