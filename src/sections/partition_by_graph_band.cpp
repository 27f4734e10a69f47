// The default split of a level set. A level set of the graph distance is jagged: its crossings
// bunch beside vertices and leave gaps of several edge lengths where the cut of the graph
// meanders, so no distance threshold on the crossings alone separates gaps from branches at
// every sampling density. A band of the graph a few edge lengths thick around the level is a
// strip of the surface instead, which stays connected along a ring and breaks only where the
// surface itself does (between branches). Its half-width is measured in the local edge length
// so that sparse parts of an unevenly sampled cloud get a wider band.
//
// A band that wide also joins two tubes that lie closer than its width: the sibling twigs
// beyond a narrow crotch stay one section for several levels after the level set itself has
// split (the merged zone that branch placement later drops). Such a section is no ring; where a
// thinner band cuts it into whole rings that lie apart, it is split along them
// (split_straddling_sections).

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/grouped_indices.hpp"
#include "detail/parallel_buckets.hpp"
#include "detail/union_find.hpp"
#include "geoskel/default_init_allocator.hpp"
#include "geoskel/sections.hpp"
#include "sections/distinct_rings.hpp"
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

// The thinner band's half-width, as a share of the band's. On the quality suite (154 cases),
// against no split, the mean of means went 0.0626 -> 0.0617 r at 0.5 (18 cases worse), 0.0604 r
// at 0.65 (8 worse), 0.0604 r at 0.75 (3 worse), 0.0608 r at 0.8 (3 worse): the thinner the band,
// the more often it cuts one ring into arcs that pass as rings.
constexpr double kThinBandShare = 0.75;
// A piece must hold at least this many crossings, and this share of its section's, to count
// as a ring: a few crossings fit any circle.
constexpr std::size_t kMinRingCrossings = 8;
constexpr std::size_t kMinRingShare = 8;  // 1 / 8 of the section
// Ring tests take about this many crossings of a piece (every k-th): the sections of a dense
// cloud hold a thousand, and a circle needs far fewer. Whether a section is a ring at all is
// asked of every section, so on fewer still. With these the split costs the 1M-point tree's
// sections stage about 0.07 s of 0.35 s at 2 threads.
constexpr std::size_t kMaxRingTestPoints = 256;
constexpr std::size_t kMaxSectionTestPoints = 64;

/// What split_straddling_sections needs beyond the level's band.
struct StraddleInputs {
  const PointCloud& cloud;
  const GeodesicField& field;
  const std::vector<float>& scale;
  double thin_half_width;  // in the vertex's scale
};

/// The positions of about `most` of the level's crossings `members` (every k-th).
std::vector<Vec3> ring_test_points(const PointCloud& cloud, const LevelSets& levels,
                                   std::uint32_t level, std::span<const std::uint32_t> members,
                                   std::size_t most = kMaxRingTestPoints) {
  const std::size_t stride = (members.size() + most - 1) / most;
  std::vector<Vec3> out;
  out.reserve(members.size() / std::max<std::size_t>(stride, 1) + 1);
  for (std::size_t k = 0; k < members.size(); k += stride)
    out.push_back(crossing_position(cloud, levels.crossings[levels.offsets[level] + members[k]]));
  return out;
}

/// The band's vertices within the thinner half-width of the level whose band component is one
/// of the sections `open`, joined by the graph's edges between them (band-local indices).
UnionFind thin_band_components(std::uint32_t level, const NeighborhoodGraph& graph,
                               const LevelSets& levels, std::span<const std::uint32_t> band,
                               const BandIndex& index, UnionFind& band_sets,
                               const std::vector<std::uint32_t>& section_of_set,
                               const std::vector<bool>& open, const StraddleInputs& in,
                               std::vector<std::uint8_t>& thin) {
  const double value = levels.values[level];
  thin.assign(band.size(), 0);
  for (std::uint32_t i = 0; i < band.size(); ++i) {
    const std::uint32_t v = band[i];
    if (std::abs(in.field.distance[v] - value) >
        in.thin_half_width * static_cast<double>(in.scale[v]))
      continue;
    const std::uint32_t section = section_of_set[band_sets.find(i)];
    thin[i] = section != kNoVertex && open[section] ? 1 : 0;
  }
  UnionFind sets(band.size());
  for (std::uint32_t i = 0; i < band.size(); ++i) {
    if (thin[i] == 0) continue;
    const std::uint32_t v = band[i];
    for (std::uint32_t e = graph.offsets[v]; e < graph.offsets[v + 1]; ++e) {
      if (graph.targets[e] <= v) continue;
      const std::int64_t j = index.find(graph.targets[e], level);
      if (j >= 0 && thin[static_cast<std::size_t>(j)] != 0)
        sets.unite(i, static_cast<std::uint32_t>(j));
    }
  }
  return sets;
}

/// The section's crossings grouped by their thin-band component: those in pieces that are whole
/// rings, and the rest (`loose`: in small or arc-shaped pieces, or off the thin band).
std::vector<RingPiece> ring_pieces(std::uint32_t level, const LevelSets& levels,
                                   std::span<const std::uint32_t> section, const BandIndex& index,
                                   const std::vector<std::uint8_t>& thin, UnionFind& sets,
                                   const StraddleInputs& in, std::vector<std::uint32_t>& loose) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> keyed;  // (thin component, crossing)
  for (std::uint32_t i : section) {
    const Crossing& c = levels.crossings[levels.offsets[level] + i];
    std::int64_t j = index.find(c.lower, level);
    if (j < 0 || thin[static_cast<std::size_t>(j)] == 0) j = index.find(c.upper, level);
    if (j >= 0 && thin[static_cast<std::size_t>(j)] != 0) {
      keyed.emplace_back(sets.find(static_cast<std::uint32_t>(j)), i);
    } else {
      loose.push_back(i);
    }
  }
  std::sort(keyed.begin(), keyed.end());
  const std::size_t min_crossings = std::max(kMinRingCrossings, section.size() / kMinRingShare);
  std::vector<RingPiece> pieces;
  for (std::size_t k = 0; k < keyed.size();) {
    RingPiece piece;
    const std::uint32_t component = keyed[k].first;
    for (; k < keyed.size() && keyed[k].first == component; ++k)
      piece.crossings.push_back(keyed[k].second);
    if (piece.crossings.size() >= min_crossings) {
      piece.points = ring_test_points(in.cloud, levels, level, piece.crossings);
      piece.circle = circle_through(piece.points);
      if (is_whole_ring(piece.points, piece.circle)) {
        pieces.push_back(std::move(piece));
        continue;
      }
    }
    loose.insert(loose.end(), piece.crossings.begin(), piece.crossings.end());
  }
  return pieces;
}

bool all_apart(const std::vector<RingPiece>& pieces) {
  for (std::size_t a = 0; a < pieces.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (!rings_apart(pieces[a], pieces[b])) return false;
    }
  }
  return true;
}

/// Relabels a section's crossings by its ring pieces (the first keeps the section's label, the
/// others take new ones); a loose crossing joins the piece whose circle it lies nearest.
void relabel_by_pieces(std::uint32_t level, const LevelSets& levels, std::uint32_t section_label,
                       const std::vector<RingPiece>& pieces,
                       const std::vector<std::uint32_t>& loose, const PointCloud& cloud,
                       std::vector<std::uint32_t>& label, std::uint32_t& count) {
  std::vector<std::uint32_t> piece_label(pieces.size(), section_label);
  for (std::size_t k = 1; k < pieces.size(); ++k) piece_label[k] = count++;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    for (std::uint32_t i : pieces[k].crossings) label[i] = piece_label[k];
  }
  for (std::uint32_t i : loose) {
    const Vec3 p = crossing_position(cloud, levels.crossings[levels.offsets[level] + i]);
    std::size_t nearest = 0;
    double nearest_gap = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const double gap = std::abs(distance(p, pieces[k].circle.centre) - pieces[k].circle.radius);
      if (gap < nearest_gap) {
        nearest_gap = gap;
        nearest = k;
      }
    }
    label[i] = piece_label[nearest];
  }
}

/// Splits the level's sections that are no ring but whose crossings fall, in the thinner band,
/// into whole rings that lie apart. `band_sets` are the band's components and `section_of_set`
/// the section of each component's root (kNoVertex where no crossing took it). Returns whether
/// any section was split.
bool split_straddling_sections(std::uint32_t level, const NeighborhoodGraph& graph,
                               const LevelSets& levels, std::span<const std::uint32_t> band,
                               const BandIndex& index, UnionFind& band_sets,
                               const std::vector<std::uint32_t>& section_of_set,
                               const StraddleInputs& in, std::vector<std::uint32_t>& label,
                               std::uint32_t& count) {
  const GroupedIndices sections(label.size(), count,
                                [&label](std::size_t i) { return std::int64_t{label[i]}; });
  std::vector<bool> open(count, false);
  bool any_open = false;
  for (std::uint32_t s = 0; s < count; ++s) {
    if (sections.count(s) < 2 * kMinRingCrossings) continue;
    const std::vector<Vec3> points =
        ring_test_points(in.cloud, levels, level, sections.of(s), kMaxSectionTestPoints);
    open[s] = !circle_through(points).fitted;
    any_open = any_open || open[s];
  }
  if (!any_open) return false;
  std::vector<std::uint8_t> thin;
  UnionFind sets = thin_band_components(level, graph, levels, band, index, band_sets,
                                        section_of_set, open, in, thin);
  bool split = false;
  for (std::uint32_t s = 0; s < open.size(); ++s) {
    if (!open[s]) continue;
    std::vector<std::uint32_t> loose;
    const std::vector<RingPiece> pieces =
        ring_pieces(level, levels, sections.of(s), index, thin, sets, in, loose);
    if (pieces.size() < 2 || !all_apart(pieces)) continue;
    relabel_by_pieces(level, levels, s, pieces, loose, in.cloud, label, count);
    split = true;
  }
  return split;
}

/// Makes the labels dense in crossing order (0.. in order of each label's first crossing);
/// `slots` bounds the labels. Returns the map from old labels to new (kNoVertex where unused).
std::vector<std::uint32_t> make_dense(std::vector<std::uint32_t>& label, std::size_t slots,
                                      std::uint32_t& count) {
  std::vector<std::uint32_t> dense(slots, kNoVertex);
  count = 0;
  for (std::uint32_t& l : label) {
    if (dense[l] == kNoVertex) dense[l] = count++;
    l = dense[l];
  }
  return dense;
}

std::vector<std::uint32_t> label_level(std::uint32_t level, const NeighborhoodGraph& graph,
                                       const LevelSets& levels, const BandMembers& bands,
                                       BandIndex& index, const StraddleInputs* straddle,
                                       std::uint32_t& count) {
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
  const std::vector<std::uint32_t> dense = make_dense(label, band_size + crossing_count, count);
  if (straddle == nullptr) return label;
  if (split_straddling_sections(level, graph, levels, {first, band_size}, index, sets, dense,
                                *straddle, label, count))
    make_dense(label, count, count);
  return label;
}

}  // namespace

std::vector<std::vector<std::uint32_t>> partition_by_graph_band(
    const PointCloud& cloud, const NeighborhoodGraph& graph, const GraphComponents& components,
    const GeodesicField& field, const LevelSets& levels, double cut_factor, bool split_straddling,
    std::vector<std::uint32_t>& counts) {
  const std::vector<float> scale = vertex_spacing(graph);
  const StraddleInputs straddle{cloud, field, scale, kThinBandShare * cut_factor};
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
      labels[level] = label_level(level, graph, levels, bands, index,
                                  split_straddling ? &straddle : nullptr, counts[level]);
    }
  }
  return labels;
}

}  // namespace geoskel::detail
