// The level sets S_i of paper §4: every graph edge whose (linearly interpolated) distance
// crosses d_i contributes one point.

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/parallel_buckets.hpp"
#include "geoskel/error.hpp"
#include "geoskel/level_sets.hpp"

namespace geoskel {
namespace {

// A guard against a degenerate rule, e.g. d_max / mean edge length on a cloud with a few
// tiny edges, asking for more levels than any cloud can resolve.
constexpr double kMaxLevelsPerComponent = 1e6;

// LevelSets::offsets are 32-bit.
constexpr std::uint64_t kMaxCrossings = std::numeric_limits<std::uint32_t>::max();

struct ComponentLevels {
  const double* base;   // every component's level values, one after the other
  const double* first;  // this component's, ascending
  const double* last;
};

/// Calls visit(level, u, v, edge) for every crossing of an edge u -> v leaving a vertex of
/// [begin, end) upward (d(u) < d(v)), in vertex, edge, level order.
template <class LevelsOf, class Visit>
void for_each_crossing(const NeighborhoodGraph& graph, const GeodesicField& field,
                       const LevelsOf& levels_of, std::size_t begin, std::size_t end,
                       const Visit& visit) {
  for (std::size_t s = begin; s < end; ++s) {
    const auto u = static_cast<std::uint32_t>(s);
    const ComponentLevels levels = levels_of(u);
    const double du = field.distance[u];
    const double* first = std::upper_bound(levels.first, levels.last, du);
    for (std::uint32_t e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
      const std::uint32_t v = graph.targets[e];
      const double dv = field.distance[v];
      if (!(dv > du)) continue;
      for (const double* level = first; level != levels.last && *level <= dv; ++level)
        visit(static_cast<std::size_t>(level - levels.base), u, v, e);
    }
  }
}

}  // namespace

std::vector<double> level_values(double max_distance, double mean_edge_length,
                                 const LevelSpacing& spacing) {
  if (!(max_distance > 0.0) || !std::isfinite(max_distance)) return {};
  double k = spacing.level_count;
  if (spacing.level_count <= 0) {
    k = mean_edge_length > 0.0 ? std::round(max_distance / mean_edge_length) : 1.0;
  }
  k = std::clamp(k, 1.0, kMaxLevelsPerComponent);
  const auto count = static_cast<std::size_t>(k);
  const double low = spacing.alpha * max_distance;
  const double high = spacing.beta * max_distance;
  std::vector<double> values(count);
  if (count == 1) {
    values[0] = 0.5 * (low + high);
    return values;
  }
  const double step = (high - low) / static_cast<double>(count - 1);
  for (std::size_t i = 0; i < count; ++i) values[i] = low + step * static_cast<double>(i);
  return values;
}

std::uint32_t LevelSets::find_crossing(std::uint32_t level, std::uint32_t lower,
                                       std::uint32_t upper) const {
  const auto first = crossings.begin() + offsets[level];
  const auto last = crossings.begin() + offsets[level + 1];
  const auto it = std::lower_bound(
      first, last, std::pair{lower, upper},
      [](const Crossing& c, const std::pair<std::uint32_t, std::uint32_t>& key) {
        return c.lower < key.first || (c.lower == key.first && c.upper < key.second);
      });
  if (it == last || it->lower != lower || it->upper != upper) return kNoVertex;
  return static_cast<std::uint32_t>(it - crossings.begin());
}

LevelSets extract_level_sets(const NeighborhoodGraph& graph, const GeodesicField& field,
                             const GraphComponents& components, const LevelSpacing& spacing) {
  LevelSets sets;
  const std::size_t component_count = components.count();
  sets.component_first_level.assign(component_count + 1, 0);
  {
    // d_max per component, then its levels.
    std::vector<double> max_distance(component_count, 0.0);
    for (std::size_t v = 0; v < field.distance.size(); ++v) {
      const double d = field.distance[v];
      double& slot = max_distance[components.label[v]];
      if (std::isfinite(d) && d > slot) slot = d;
    }
    const double mean_length = mean_edge_length(graph);
    for (std::size_t c = 0; c < component_count; ++c) {
      const std::vector<double> values = level_values(max_distance[c], mean_length, spacing);
      sets.values.insert(sets.values.end(), values.begin(), values.end());
      sets.level_component.insert(sets.level_component.end(), values.size(),
                                  static_cast<std::uint32_t>(c));
      sets.component_first_level[c + 1] = static_cast<std::uint32_t>(sets.values.size());
    }
  }
  const std::size_t vertex_count = graph.vertex_count();
  auto levels_of = [&](std::uint32_t u) {
    const std::uint32_t c = components.label[u];
    return ComponentLevels{sets.values.data(), sets.values.data() + sets.component_first_level[c],
                           sets.values.data() + sets.component_first_level[c + 1]};
  };

  // Grouped by level in parallel, in (lower, upper) order inside each level.
  std::vector<std::uint64_t> offsets;
  const std::uint64_t total = detail::bucket_in_order(
      vertex_count, sets.values.size(),
      [&](std::size_t begin, std::size_t end, const auto& emit) {
        for_each_crossing(
            graph, field, levels_of, begin, end,
            [&](std::size_t level, std::uint32_t u, std::uint32_t v, std::uint32_t e) {
              emit(level, [&] {
                const double du = field.distance[u];
                const double dv = field.distance[v];
                return Crossing{u, v, static_cast<float>((sets.values[level] - du) / (dv - du)),
                                graph.lengths[e]};
              });
            });
      },
      offsets, sets.crossings, kMaxCrossings);
  if (total > kMaxCrossings) {
    throw Error(ErrorKind::kLimit, "too many level-set crossings for 32-bit offsets");
  }
  sets.offsets.assign(offsets.begin(), offsets.end());  // each within 32 bits, checked above
  return sets;
}

}  // namespace geoskel
