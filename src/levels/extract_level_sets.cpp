// The level sets S_i of paper §4: every graph edge whose (linearly interpolated) distance
// crosses d_i contributes one point.

#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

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

  // Each thread takes one run of vertices. Pass 1 counts its crossings per level; from the
  // counts every (level, thread) pair gets its slice of the output, so pass 2 writes each
  // crossing straight into place, in (level, lower, upper) order: inside a level the threads'
  // runs follow each other in vertex order, whatever the number of threads.
  const std::size_t level_count = sets.values.size();
  std::vector<std::vector<std::uint64_t>> slot;  // per thread, per level: next output position
  std::uint64_t total = 0;
#pragma omp parallel
  {
    const auto thread_count = static_cast<std::size_t>(omp_get_num_threads());
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t begin = vertex_count * thread / thread_count;
    const std::size_t end = vertex_count * (thread + 1) / thread_count;
#pragma omp single
    slot.assign(thread_count, std::vector<std::uint64_t>(level_count, 0));
    std::vector<std::uint64_t>& mine = slot[thread];
    for_each_crossing(
        graph, field, levels_of, begin, end,
        [&](std::size_t level, std::uint32_t, std::uint32_t, std::uint32_t) { ++mine[level]; });
#pragma omp barrier
#pragma omp single
    {
      sets.offsets.assign(level_count + 1, 0);
      for (std::size_t level = 0; level < level_count; ++level) {
        sets.offsets[level] = static_cast<std::uint32_t>(total);  // checked below
        for (std::vector<std::uint64_t>& counts : slot) {
          const std::uint64_t count = counts[level];
          counts[level] = total;
          total += count;
        }
      }
      if (total <= kMaxCrossings) {
        sets.offsets[level_count] = static_cast<std::uint32_t>(total);
        sets.crossings.resize(total);
      }
    }
    if (total <= kMaxCrossings) {
      for_each_crossing(graph, field, levels_of, begin, end,
                        [&](std::size_t level, std::uint32_t u, std::uint32_t v, std::uint32_t e) {
                          const double du = field.distance[u];
                          const double dv = field.distance[v];
                          sets.crossings[mine[level]++] = Crossing{
                              u, v, static_cast<float>((sets.values[level] - du) / (dv - du)),
                              graph.lengths[e]};
                        });
    }
  }
  if (total > kMaxCrossings) {
    throw Error(ErrorKind::kLimit, "too many level-set crossings for 32-bit offsets");
  }
  return sets;
}

}  // namespace geoskel
