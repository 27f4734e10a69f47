// N(X, n) of paper §3 from the nearest-neighbour lists: symmetric, compact CSR; with an
// automatic n: the floor, with the parts it leaves apart joined by their shortest edges.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>

#include "geoskel/default_init_allocator.hpp"
#include "geoskel/error.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "neighborhood/bridge_edges.hpp"
#include "neighborhood/join_components.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"
#include "neighborhood/share_along_lines.hpp"
#include "neighborhood/slice_stack.hpp"

namespace geoskel {
namespace {

// A planar scan's band spans this share of the bridge between two planes at each end: a
// bridge climbs at most its length in the geodesic, about half of it on either side of the
// level between its ends. The whole length made the bands of thin branches, where the planes
// lie about a radius apart, span neighbouring branches (tree d4 s1, planar: 0.42 r mean
// distance; 0.09 at half).
constexpr double kPlaneStepShare = 0.5;

/// Extra edges between contours, and the ones that set how thick a level's band must be.
struct ContourBridges {
  std::vector<detail::Edge> edges;      ///< sorted pairs (i < j), without repeats
  std::vector<detail::Edge> gap_edges;  ///< those joining contours a geodesic step apart
  double gap_share = 1.0;               ///< of a gap edge's length, the band's half-width
  std::size_t plane_count = 0;          ///< the planes of a planar scan; 0: not one
};

/// The n-th neighbour distance of every point, its local sampling distance.
DefaultInitVector<float> nth_neighbor_distance(const PointCloud& cloud,
                                               const detail::NearestNeighborLists& lists,
                                               std::size_t n) {
  DefaultInitVector<float> out(cloud.size());
  const auto signed_count = static_cast<std::int64_t>(cloud.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    out[i] = static_cast<float>(
        distance(cloud.points[i], cloud.points[lists.indices[i * lists.row_length + n - 1]]));
  }
  return out;
}

/// Per vertex, the largest share of a gap edge's length at it: how far apart in the geodesic
/// its contour and the next may lie, which the level-set band must span.
void add_contour_gaps(NeighborhoodGraph& graph, const PointCloud& cloud,
                      const ContourBridges& bridges) {
  if (bridges.gap_edges.empty()) return;
  graph.contour_gap.assign(cloud.size(), 0.0F);
  for (const auto& [i, j] : bridges.gap_edges) {
    const auto gap =
        static_cast<float>(bridges.gap_share * distance(cloud.points[i], cloud.points[j]));
    graph.contour_gap[i] = std::max(graph.contour_gap[i], gap);
    graph.contour_gap[j] = std::max(graph.contour_gap[j], gap);
  }
}

/// The order-n edges of the lists (minus the cut ones), each with whether it must also be
/// added in reverse: i -> j is stored in row i, and in row j unless j -> i is an edge too. A
/// mutual pair (most pairs) is then stored once per row, with no duplicate to sort away.
struct DirectedEdges {
  std::size_t order = 0;
  DefaultInitVector<char> kind;  // per (i, rank): 0 cut, 1 kept, 2 kept and added to row j too

  static constexpr char kCut = 0;
  static constexpr char kKept = 1;
  static constexpr char kKeptAndReversed = 2;
};

/// An edge i -> j (j among the n nearest of i) is cut when it is longer than max_edge_ratio
/// times j's n-th neighbour distance: j is within i's own scale, so only j's can cut it. The
/// reverse j -> i, where i is among j's n nearest, is cut by i's scale in turn, so one length
/// and the two scales settle both directions.
DirectedEdges directed_edges(const PointCloud& cloud, const detail::NearestNeighborLists& lists,
                             std::size_t order, double max_edge_ratio) {
  const std::size_t count = cloud.size();
  const bool cuts = max_edge_ratio > 0.0;
  const DefaultInitVector<float> scale =
      cuts ? nth_neighbor_distance(cloud, lists, order) : DefaultInitVector<float>{};
  auto too_long = [&](double length, std::uint32_t end) {
    return cuts && length > max_edge_ratio * static_cast<double>(scale[end]);
  };
  // Whether j is among the order nearest of i: all of them compared, without an early exit
  // whose branch would be mispredicted about once an edge.
  auto in_first = [&](std::uint32_t i, std::uint32_t j) {
    const std::uint32_t* row = lists.indices.data() + std::size_t{i} * lists.row_length;
    bool found = false;
    for (std::size_t r = 0; r < order; ++r) found |= row[r] == j;
    return found;
  };
  DirectedEdges edges;
  edges.order = order;
  edges.kind.resize(count * order);  // every entry is written below
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::uint32_t>(s);
    for (std::size_t r = 0; r < order; ++r) {
      const std::uint32_t j = lists.indices[std::size_t{i} * lists.row_length + r];
      const double length = cuts ? distance(cloud.points[i], cloud.points[j]) : 0.0;
      char& kind = edges.kind[std::size_t{i} * order + r];
      if (too_long(length, j)) {
        kind = DirectedEdges::kCut;
      } else {
        const bool mutual = in_first(j, i) && !too_long(length, i);
        kind = mutual ? DirectedEdges::kKept : DirectedEdges::kKeptAndReversed;
      }
    }
  }
  return edges;
}

/// Sorts each row of a CSR by target and drops repeats (bridges may repeat a kNN edge),
/// compacting the rows in place when any were dropped.
void sort_and_deduplicate_rows(std::vector<std::uint32_t>& offsets,
                               DefaultInitVector<std::uint32_t>& targets) {
  const std::size_t count = offsets.size() - 1;
  DefaultInitVector<std::uint32_t> unique_degree(count);  // every entry is written below
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    auto first = targets.begin() + static_cast<std::ptrdiff_t>(offsets[i]);
    auto last = targets.begin() + static_cast<std::ptrdiff_t>(offsets[i + 1]);
    std::sort(first, last);
    unique_degree[i] = static_cast<std::uint32_t>(std::unique(first, last) - first);
  }
  bool any_repeat = false;
  for (std::size_t i = 0; i < count && !any_repeat; ++i)
    any_repeat = unique_degree[i] != offsets[i + 1] - offsets[i];
  if (!any_repeat) return;
  std::uint32_t write = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t read = offsets[i];
    offsets[i] = write;
    for (std::uint32_t e = 0; e < unique_degree[i]; ++e) targets[write++] = targets[read + e];
  }
  offsets[count] = write;
  targets.resize(write);
}

/// Symmetric CSR of the order-n graph: row i holds the n nearest of i and every j that has i
/// among its n nearest, sorted by index, without repeats; minus the edges too long for the
/// scale at one end (max_edge_ratio > 0).
NeighborhoodGraph symmetric_graph(const PointCloud& cloud,
                                  const detail::NearestNeighborLists& lists,
                                  const ContourBridges& bridges, int n, double max_edge_ratio) {
  const std::size_t count = cloud.size();
  const auto order = static_cast<std::size_t>(n);
  const DirectedEdges edges = directed_edges(cloud, lists, order, max_edge_ratio);
  auto neighbor = [&](std::size_t i, std::size_t r) {
    return lists.indices[i * lists.row_length + r];
  };
  const auto signed_count = static_cast<std::int64_t>(count);
  // Row i holds i's own kept edges first, then the edges added to it from other rows
  // (reversed ones and bridges). Both parts are filled from all threads: the own part without
  // contention, the added part through an atomic cursor per row. The order inside a row is
  // then arbitrary, and the row sort below makes it the same whatever the threads did.
  std::vector<std::uint32_t> own(count, 0);
  std::vector<std::uint32_t> added(count, 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    for (std::size_t r = 0; r < order; ++r) {
      const char kind = edges.kind[i * order + r];
      if (kind == DirectedEdges::kCut) continue;
      ++own[i];
      if (kind == DirectedEdges::kKeptAndReversed)
        std::atomic_ref<std::uint32_t>(added[neighbor(i, r)])
            .fetch_add(1, std::memory_order_relaxed);
    }
  }
  for (const auto& [i, j] : bridges.edges) {
    ++added[i];
    ++added[j];
  }
  NeighborhoodGraph graph;
  graph.neighbor_count = n;
  graph.offsets.assign(count + 1, 0);
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < count; ++i) {
    total += std::uint64_t{own[i]} + added[i];
    if (total > 0xFFFFFFF0ull) {
      throw Error(ErrorKind::kLimit, "neighborhood graph too large for 32-bit indices");
    }
    graph.offsets[i + 1] = static_cast<std::uint32_t>(total);
  }
  graph.targets.resize(graph.offsets[count]);  // not zero-filled: the loops below write it all
  // added becomes the fill position of each row's added part.
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    added[i] = graph.offsets[i] + own[i];
    std::uint32_t next = graph.offsets[i];
    for (std::size_t r = 0; r < order; ++r) {
      if (edges.kind[i * order + r] != DirectedEdges::kCut) graph.targets[next++] = neighbor(i, r);
    }
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    for (std::size_t r = 0; r < order; ++r) {
      if (edges.kind[i * order + r] != DirectedEdges::kKeptAndReversed) continue;
      const std::uint32_t slot = std::atomic_ref<std::uint32_t>(added[neighbor(i, r)])
                                     .fetch_add(1, std::memory_order_relaxed);
      graph.targets[slot] = static_cast<std::uint32_t>(i);
    }
  }
  for (const auto& [i, j] : bridges.edges) {
    graph.targets[added[i]++] = j;
    graph.targets[added[j]++] = i;
  }
  sort_and_deduplicate_rows(graph.offsets, graph.targets);
  graph.lengths.resize(graph.targets.size());  // not zero-filled: the loop below writes it all
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto i = static_cast<std::size_t>(s);
    for (std::uint32_t e = graph.offsets[i]; e < graph.offsets[i + 1]; ++e) {
      graph.lengths[e] =
          static_cast<float>(distance(cloud.points[i], cloud.points[graph.targets[e]]));
    }
  }
  add_contour_gaps(graph, cloud, bridges);
  graph.plane_count = bridges.plane_count;
  return graph;
}

/// The edges between neighbouring contours: across the planes of a planar scan where the cloud
/// is one, else between the points whose nearest neighbours lie along a line. The latter are
/// found at the smallest order tried: a contour point is one whose nearest few neighbours lie
/// along a line, and they do at every order until n reaches the next contour.
ContourBridges contour_bridges(const PointCloud& cloud, const detail::NearestNeighborLists& lists,
                               const std::optional<detail::SliceStack>& stack,
                               std::size_t smallest_order) {
  ContourBridges out;
  if (stack) {
    detail::SliceBridges bridges = detail::find_slice_bridges(cloud, lists, *stack);
    std::merge(bridges.between_planes.begin(), bridges.between_planes.end(),
               bridges.within_planes.begin(), bridges.within_planes.end(),
               std::back_inserter(out.edges));
    out.gap_edges = std::move(bridges.between_planes);
    out.gap_share = kPlaneStepShare;
    out.plane_count = stack->slice_count();
    return out;
  }
  out.edges = detail::find_bridge_edges(cloud, lists, smallest_order);
  out.gap_edges = out.edges;
  return out;
}

// Above this share of points whose nearest neighbours run along a line, a cloud is taken for
// one whose twigs are lines of points (share_along_lines). Measured at n = 10: every cloud of
// the synthetic suite 0.57 % at most (surfaces sampled uniformly), the meshes of shared/data
// 0.7 % at most but the horse's 2-5 % (rings of vertices); the TreePointCloud scans 6-40 % (but
// the 677-point tree_large_0 res_50, 1.3 %), the TLS trees 5.8-7.6 %.
constexpr double kTwigLineShare = 0.02;

/// The automatic n: the floor, or twig_neighbor_count where the cloud's twigs are lines of
/// points (more than kTwigLineShare of them see their floor-many nearest along a line) and it
/// is no planar scan (whose contours are lines by construction). There the floor's neighbours
/// reach across to the next twig: on the TreePointCloud scans (ground truth), n = 5 took the
/// tree preset's mean of means 2.85 -> 1.95 r (27 of 28 rows more coverage), on aRchi's TLS
/// tree the reference's coverage 66 -> 80 %.
int automatic_order(const PointCloud& cloud, const detail::NearestNeighborLists& lists,
                    const std::optional<detail::SliceStack>& stack, int floor,
                    int twig_neighbor_count) {
  if (twig_neighbor_count <= 0 || twig_neighbor_count >= floor || stack) return floor;
  const double share = detail::share_along_lines(cloud, lists, static_cast<std::size_t>(floor));
  return share > kTwigLineShare ? twig_neighbor_count : floor;
}

}  // namespace

namespace detail {

/// The orders the automatic n uses, clamped to what the cloud allows.
struct OrderRange {
  int first = 0;  ///< n, the neighbours asked for first
  int cap = 0;    ///< neighbours searched for the edges that join the graph's parts
};

OrderRange order_range(std::size_t count, int neighbor_count, int min_neighbor_count,
                       int max_neighbor_count) {
  if (count < 2) {
    throw Error(ErrorKind::kBadGeometry,
                "a neighborhood graph needs at least 2 points, got " + std::to_string(count));
  }
  const int largest_possible = static_cast<int>(std::min<std::size_t>(count - 1, 1u << 20));
  if (neighbor_count > 0) {
    if (neighbor_count > largest_possible) {
      throw Error(ErrorKind::kBadGeometry,
                  "--neighbors " + std::to_string(neighbor_count) + " needs at least " +
                      std::to_string(neighbor_count + 1) + " points, got " + std::to_string(count));
    }
    return {neighbor_count, neighbor_count};
  }
  OrderRange range;
  range.cap = std::max(1, std::min(max_neighbor_count, largest_possible));
  range.first = std::max(1, std::min(min_neighbor_count, range.cap));
  return range;
}

std::size_t first_query_size(std::size_t count, int neighbor_count, int min_neighbor_count,
                             int max_neighbor_count) {
  return static_cast<std::size_t>(
      order_range(count, neighbor_count, min_neighbor_count, max_neighbor_count).first);
}

NeighborhoodGraph build_neighborhood_graph_from(const PointCloud& cloud, NearestNeighborLists lists,
                                                int neighbor_count, int min_neighbor_count,
                                                int max_neighbor_count, double max_edge_ratio,
                                                bool bridge_contours, GraphComponents* components,
                                                int twig_neighbor_count) {
  const std::size_t count = cloud.size();
  OrderRange range = order_range(count, neighbor_count, min_neighbor_count, max_neighbor_count);
  // Only a cloud apart at n pays for a query at the cap (below); the others ask for n only.
  if (lists.row_length < static_cast<std::size_t>(range.first)) {
    lists = find_nearest_neighbors(cloud, static_cast<std::size_t>(range.first));
  }
  const bool twig_order_wanted = neighbor_count == 0 && twig_neighbor_count > 0;
  const std::optional<SliceStack> stack = bridge_contours || twig_order_wanted
                                              ? find_slice_stack(cloud, lists)
                                              : std::optional<SliceStack>{};
  if (twig_order_wanted)
    range.first = automatic_order(cloud, lists, stack, range.first, twig_neighbor_count);
  ContourBridges bridges =
      bridge_contours ? contour_bridges(cloud, lists, stack, static_cast<std::size_t>(range.first))
                      : ContourBridges{};
  lists.index.reset();  // its memory is wanted for the graph now
  if (neighbor_count > 0)
    return symmetric_graph(cloud, lists, bridges, neighbor_count, max_edge_ratio);
  // Most clouds are connected at the floor order already, and then n is the floor: its graph
  // and components settle that, and the components are wanted next anyway. Its cut edges only
  // take edges away, so where the cut graph is connected the whole one is too.
  NeighborhoodGraph floor = symmetric_graph(cloud, lists, bridges, range.first, max_edge_ratio);
  GraphComponents floor_components = find_connected_components(floor);
  auto floor_chosen = [&] {
    if (components != nullptr) *components = std::move(floor_components);
    return std::move(floor);
  };
  if (floor_components.count() <= 1 || range.cap <= range.first) return floor_chosen();
  // Apart at the floor: the parts that the cap's neighbours reach are joined by their shortest
  // edges, and n stays the floor. Raising n until they joined (as before) added the longer
  // edges everywhere, across neighbouring twigs: on the aRchi TLS tree n went to 22 and the
  // coverage of its reference fell to 41 % (61 % at the floor with the joins).
  if (lists.row_length < static_cast<std::size_t>(range.cap)) {
    lists = find_nearest_neighbors(cloud, static_cast<std::size_t>(range.cap));
  }
  const std::vector<detail::Edge> joins = detail::join_components(cloud, lists, floor_components);
  if (joins.empty()) return floor_chosen();
  // The joins are added like the contour bridges' edges, in place; the gap edges, which set
  // the band's width, are left as they were.
  std::vector<detail::Edge> edges;
  edges.reserve(bridges.edges.size() + joins.size());
  std::merge(bridges.edges.begin(), bridges.edges.end(), joins.begin(), joins.end(),
             std::back_inserter(edges));
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  bridges.edges = std::move(edges);
  floor = {};  // its memory, for the joined graph
  NeighborhoodGraph graph = symmetric_graph(cloud, lists, bridges, range.first, max_edge_ratio);
  graph.join_count = joins.size();
  if (components != nullptr) *components = find_connected_components(graph);
  return graph;
}

}  // namespace detail

NeighborhoodGraph build_neighborhood_graph(const PointCloud& cloud, int neighbor_count,
                                           int min_neighbor_count, int max_neighbor_count,
                                           double max_edge_ratio, bool bridge_contours,
                                           int twig_neighbor_count) {
  const std::size_t first = detail::first_query_size(cloud.size(), neighbor_count,
                                                     min_neighbor_count, max_neighbor_count);
  return detail::build_neighborhood_graph_from(
      cloud, detail::find_nearest_neighbors(cloud, first), neighbor_count, min_neighbor_count,
      max_neighbor_count, max_edge_ratio, bridge_contours, nullptr, twig_neighbor_count);
}

std::vector<float> vertex_mean_edge_length(const NeighborhoodGraph& graph) {
  std::vector<float> out(graph.vertex_count(), 0.0F);
  const auto signed_count = static_cast<std::int64_t>(out.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto v = static_cast<std::size_t>(s);
    double sum = 0.0;
    for (std::uint32_t e = graph.offsets[v]; e < graph.offsets[v + 1]; ++e) sum += graph.lengths[e];
    const std::uint32_t degree = graph.offsets[v + 1] - graph.offsets[v];
    out[v] = degree > 0 ? static_cast<float>(sum / degree) : 0.0F;
  }
  return out;
}

std::vector<float> vertex_spacing(const NeighborhoodGraph& graph) {
  std::vector<float> out = vertex_mean_edge_length(graph);
  if (graph.contour_gap.empty()) return out;
  const auto signed_count = static_cast<std::int64_t>(out.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto v = static_cast<std::size_t>(s);
    out[v] = std::max(out[v], graph.contour_gap[v]);
  }
  return out;
}

double mean_edge_length(const NeighborhoodGraph& graph) {
  if (graph.lengths.empty()) return 0.0;
  // Summed in blocks of a fixed size, in parallel, and the blocks' sums in order: the same
  // sum whatever the threads, without one chain of dependent additions over every edge.
  constexpr std::size_t kBlock = 1 << 14;
  const std::size_t size = graph.lengths.size();
  const std::size_t block_count = (size + kBlock - 1) / kBlock;
  std::vector<double> block_sum(block_count, 0.0);
  const auto signed_blocks = static_cast<std::int64_t>(block_count);
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < signed_blocks; ++b) {
    const std::size_t first = static_cast<std::size_t>(b) * kBlock;
    const std::size_t last = std::min(size, first + kBlock);
    double sum = 0.0;
    for (std::size_t e = first; e < last; ++e) sum += graph.lengths[e];
    block_sum[static_cast<std::size_t>(b)] = sum;
  }
  double sum = 0.0;
  for (const double part : block_sum) sum += part;
  return sum / static_cast<double>(size);
}

}  // namespace geoskel
