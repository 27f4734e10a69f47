// The level sets S_i of paper §4: every graph edge whose (linearly interpolated) distance
// crosses d_i contributes one point.

#include <algorithm>
#include <cmath>

#include "geoskel/level_sets.hpp"

namespace geoskel {
namespace {

// A guard against a degenerate rule, e.g. d_max / mean edge length on a cloud with a few
// tiny edges, asking for more levels than any cloud can resolve.
constexpr double kMaxLevelsPerComponent = 1e6;

struct ComponentLevels {
  std::uint32_t component;
  const double* first;  // the component's level values, ascending
  const double* last;
};

/// Number of crossings contributed by the edges leaving `u` upward.
std::uint32_t count_crossings_from(std::uint32_t u, const NeighborhoodGraph& graph,
                                   const GeodesicField& field, const ComponentLevels& levels) {
  const double du = field.distance[u];
  std::uint32_t count = 0;
  const double* begin = std::upper_bound(levels.first, levels.last, du);
  for (std::uint32_t e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
    const double dv = field.distance[graph.targets[e]];
    if (!(dv > du)) continue;
    count += static_cast<std::uint32_t>(std::upper_bound(begin, levels.last, dv) - begin);
  }
  return count;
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
    return ComponentLevels{c, sets.values.data() + sets.component_first_level[c],
                           sets.values.data() + sets.component_first_level[c + 1]};
  };

  // Pass 1: crossings per vertex, so pass 2 can write in vertex order from several threads.
  std::vector<std::uint64_t> vertex_start(vertex_count + 1, 0);
  const auto signed_count = static_cast<std::int64_t>(vertex_count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto u = static_cast<std::uint32_t>(s);
    vertex_start[u + 1] = count_crossings_from(u, graph, field, levels_of(u));
  }
  for (std::size_t v = 0; v < vertex_count; ++v) vertex_start[v + 1] += vertex_start[v];

  // Pass 2: the crossings in (lower, upper, level) order, with their level alongside.
  std::vector<Crossing> by_vertex(vertex_start[vertex_count]);
  std::vector<std::uint32_t> crossing_level(by_vertex.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto u = static_cast<std::uint32_t>(s);
    const ComponentLevels levels = levels_of(u);
    const double du = field.distance[u];
    std::uint64_t out = vertex_start[u];
    const double* begin = std::upper_bound(levels.first, levels.last, du);
    for (std::uint32_t e = graph.offsets[u]; e < graph.offsets[u + 1]; ++e) {
      const std::uint32_t v = graph.targets[e];
      const double dv = field.distance[v];
      if (!(dv > du)) continue;
      for (const double* level = begin; level != levels.last && *level <= dv; ++level) {
        by_vertex[out] =
            Crossing{u, v, static_cast<float>((*level - du) / (dv - du)), graph.lengths[e]};
        crossing_level[out] = static_cast<std::uint32_t>(level - sets.values.data());
        ++out;
      }
    }
  }

  // A stable counting sort by level keeps the (lower, upper) order inside each level.
  const std::size_t level_count = sets.values.size();
  sets.offsets.assign(level_count + 1, 0);
  for (std::uint32_t level : crossing_level) ++sets.offsets[level + 1];
  for (std::size_t l = 0; l < level_count; ++l) sets.offsets[l + 1] += sets.offsets[l];
  std::vector<std::uint32_t> next(sets.offsets.begin(), sets.offsets.end() - 1);
  sets.crossings.resize(by_vertex.size());
  for (std::size_t i = 0; i < by_vertex.size(); ++i) {
    sets.crossings[next[crossing_level[i]]++] = by_vertex[i];
  }
  return sets;
}

}  // namespace geoskel
