// The default split of a level set. A level set of the graph distance is jagged: its crossings
// bunch beside vertices and leave gaps of several edge lengths where the cut of the graph
// meanders, so no distance threshold on the crossings alone separates gaps from branches at
// every sampling density. A band of the graph a few edge lengths thick around the level is a
// strip of the surface instead, which stays connected along a ring and breaks only where the
// surface itself does (between branches). Its half-width is measured in the local edge length
// so that sparse parts of an unevenly sampled cloud get a wider band.

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/parallel_buckets.hpp"
#include "detail/union_find.hpp"
#include "geoskel/default_init_allocator.hpp"
#include "sections/level_partition.hpp"

namespace geoskel::detail {
namespace {

/// Per level, the sorted vertices of its band (CSR). The vertices are written by all threads
/// at once, so they are not zero-filled first (each vertex is in about 2 x cut_factor bands).
struct BandMembers {
  std::vector<std::uint64_t> offsets;
  DefaultInitVector<std::uint32_t> vertices;
};

BandMembers band_members(const GeodesicField& field, const LevelSets& levels,
                         const std::vector<std::uint32_t>& component,
                         const std::vector<float>& scale, double cut_factor) {
  const std::size_t vertex_count = field.distance.size();
  auto level_range = [&](std::size_t v, const double*& first, const double*& last) {
    const std::uint32_t c = component[v];
    const double* begin = levels.values.data() + levels.component_first_level[c];
    const double* end = levels.values.data() + levels.component_first_level[c + 1];
    const double d = field.distance[v];
    const double half = cut_factor * static_cast<double>(scale[v]);
    first = std::upper_bound(begin, end, d - half);
    last = std::lower_bound(first, end, d + half);
    if (!std::isfinite(d)) last = first;
  };
  BandMembers bands;
  bucket_in_order(
      vertex_count, levels.level_count(),
      [&](std::size_t begin, std::size_t end, const auto& emit) {
        for (std::size_t v = begin; v < end; ++v) {
          const double *first = nullptr, *last = nullptr;
          level_range(v, first, last);
          for (const double* l = first; l != last; ++l) {
            emit(static_cast<std::size_t>(l - levels.values.data()),
                 [v] { return static_cast<std::uint32_t>(v); });
          }
        }
      },
      bands.offsets, bands.vertices, std::numeric_limits<std::uint64_t>::max());
  return bands;
}

/// Where each vertex sits in the band of the level being labelled, valid where its stamp is
/// that level: one per thread, reused across levels, so lookups are O(1) without a hash map.
struct BandIndex {
  std::vector<std::uint32_t> stamp;
  std::vector<std::uint32_t> local;
  explicit BandIndex(std::size_t vertex_count)
      : stamp(vertex_count, kNoVertex), local(vertex_count) {}
  std::int64_t find(std::uint32_t v, std::uint32_t level) const {
    return stamp[v] == level ? static_cast<std::int64_t>(local[v]) : -1;
  }
};

std::vector<std::uint32_t> label_level(std::uint32_t level, const NeighborhoodGraph& graph,
                                       const LevelSets& levels, const BandMembers& bands,
                                       BandIndex& index, std::uint32_t& count) {
  const std::uint32_t* first = bands.vertices.data() + bands.offsets[level];
  const auto band_size =
      static_cast<std::uint32_t>(bands.offsets[level + 1] - bands.offsets[level]);
  for (std::uint32_t i = 0; i < band_size; ++i) {
    index.stamp[first[i]] = level;
    index.local[first[i]] = i;
  }
  UnionFind sets(band_size);
  for (std::uint32_t i = 0; i < band_size; ++i) {
    const std::uint32_t v = first[i];
    for (std::uint32_t e = graph.offsets[v]; e < graph.offsets[v + 1]; ++e) {
      if (graph.targets[e] <= v) continue;
      const std::int64_t j = index.find(graph.targets[e], level);
      if (j >= 0) sets.unite(i, static_cast<std::uint32_t>(j));
    }
  }
  // Crossings take their band component; an edge too long to have an endpoint in the band is
  // a section of its own. Labels are then made dense in crossing order.
  const std::uint32_t crossing_count = levels.offsets[level + 1] - levels.offsets[level];
  std::vector<std::uint32_t> label(crossing_count);
  for (std::uint32_t i = 0; i < crossing_count; ++i) {
    const Crossing& c = levels.crossings[levels.offsets[level] + i];
    std::int64_t j = index.find(c.lower, level);
    if (j < 0) j = index.find(c.upper, level);
    label[i] = j >= 0 ? sets.find(static_cast<std::uint32_t>(j)) : band_size + i;
  }
  std::vector<std::uint32_t> dense(band_size + crossing_count, kNoVertex);
  count = 0;
  for (std::uint32_t& l : label) {
    if (dense[l] == kNoVertex) dense[l] = count++;
    l = dense[l];
  }
  return label;
}

}  // namespace

std::vector<std::vector<std::uint32_t>> partition_by_graph_band(
    const NeighborhoodGraph& graph, const GraphComponents& components, const GeodesicField& field,
    const LevelSets& levels, double cut_factor, std::vector<std::uint32_t>& counts) {
  const std::vector<float> scale = vertex_spacing(graph);
  const BandMembers bands = band_members(field, levels, components.label, scale, cut_factor);
  std::vector<std::vector<std::uint32_t>> labels(levels.level_count());
  counts.assign(levels.level_count(), 0);
  const auto level_count = static_cast<std::int64_t>(levels.level_count());
#pragma omp parallel
  {
    BandIndex index(field.distance.size());
#pragma omp for schedule(dynamic, 4)
    for (std::int64_t l = 0; l < level_count; ++l) {
      const auto level = static_cast<std::uint32_t>(l);
      labels[level] = label_level(level, graph, levels, bands, index, counts[level]);
    }
  }
  return labels;
}

}  // namespace geoskel::detail
