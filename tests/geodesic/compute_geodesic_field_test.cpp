#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "geoskel/error.hpp"
#include "geoskel/geodesic_field.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/point_cloud.hpp"
#include "support/graph_from_edges.hpp"

namespace geoskel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Edge = test::WeightedEdge;
using test::graph_from_edges;

PointCloud random_cloud(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  PointCloud cloud;
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (std::size_t i = 0; i < count; ++i) cloud.points.push_back({u(), u(), u()});
  return cloud;
}

/// All-pairs shortest paths by Floyd-Warshall, on the same float lengths widened to double.
std::vector<std::vector<double>> floyd_warshall(const NeighborhoodGraph& g) {
  const std::size_t n = g.vertex_count();
  std::vector<std::vector<double>> d(n, std::vector<double>(n, kInf));
  for (std::size_t i = 0; i < n; ++i) {
    d[i][i] = 0.0;
    for (std::uint32_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
      d[i][g.targets[e]] = std::min(d[i][g.targets[e]], static_cast<double>(g.lengths[e]));
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      if (d[i][k] == kInf) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
      }
    }
  }
  return d;
}

/// Length of edge (u, v), or NaN when there is none.
double edge_length(const NeighborhoodGraph& g, std::uint32_t u, std::uint32_t v) {
  const auto first = g.targets.begin() + g.offsets[u];
  const auto last = g.targets.begin() + g.offsets[u + 1];
  const auto it = std::lower_bound(first, last, v);
  if (it == last || *it != v) return std::nan("");
  return static_cast<double>(g.lengths[static_cast<std::size_t>(it - g.targets.begin())]);
}

/// Checks the predecessor tree: each step is an edge with distance[v] = distance[p] + length,
/// and following predecessors reaches `source` within vertex_count steps.
void expect_tree_consistent(const NeighborhoodGraph& g, const GeodesicField& field,
                            const std::vector<std::uint32_t>& expected_root) {
  const std::size_t n = g.vertex_count();
  for (std::uint32_t v = 0; v < n; ++v) {
    if (expected_root[v] == kNoVertex) {
      EXPECT_EQ(field.predecessor[v], kNoVertex) << v;
      EXPECT_EQ(field.distance[v], kInf) << v;
      continue;
    }
    if (v == expected_root[v]) {
      EXPECT_EQ(field.predecessor[v], kNoVertex) << v;
      EXPECT_EQ(field.distance[v], 0.0) << v;
      continue;
    }
    const std::uint32_t p = field.predecessor[v];
    ASSERT_NE(p, kNoVertex) << v;
    const double length = edge_length(g, p, v);
    ASSERT_FALSE(std::isnan(length)) << "predecessor " << p << " of " << v << " is no neighbour";
    EXPECT_NEAR(field.distance[v], field.distance[p] + length, 1e-12 * (1.0 + field.distance[v]))
        << v;
    std::uint32_t at = v;
    std::size_t steps = 0;
    while (field.predecessor[at] != kNoVertex && steps <= n) {
      at = field.predecessor[at];
      ++steps;
    }
    EXPECT_EQ(at, expected_root[v]) << "path from " << v;
  }
}

TEST(ComputeGeodesicField, EqualsFloydWarshallOnKnnGraphs) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const PointCloud cloud = random_cloud(200, seed);
    const NeighborhoodGraph g = build_neighborhood_graph(cloud, 4, 4, 4);
    const auto all = floyd_warshall(g);
    const GraphComponents components = find_connected_components(g);
    // One source per component: the smallest vertex of each plus a second try at vertex 57.
    std::vector<std::uint32_t> sources(components.count(), kNoVertex);
    for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
      if (sources[components.label[v]] == kNoVertex) sources[components.label[v]] = v;
    }
    sources[components.label[57]] = 57;
    const GeodesicField field = compute_geodesic_field(g, sources);
    ASSERT_EQ(field.distance.size(), 200u);
    ASSERT_EQ(field.predecessor.size(), 200u);
    EXPECT_EQ(field.sources, sources);
    std::vector<std::uint32_t> root(200, kNoVertex);
    for (std::uint32_t v = 0; v < 200; ++v) {
      const std::uint32_t s = sources[components.label[v]];
      root[v] = s;
      EXPECT_NEAR(field.distance[v], all[s][v], 1e-12) << "seed " << seed << " vertex " << v;
    }
    expect_tree_consistent(g, field, root);
  }
}

TEST(ComputeGeodesicField, DisconnectedGraphEachSourceHasItsOwnTree) {
  // Component A: 0-1-2-3 path with a shortcut 0-3 longer than the path; B: triangle 4-5-6;
  // C: isolated vertex 7 (no source).
  const NeighborhoodGraph g = graph_from_edges(8, {{0, 1, 1.0F},
                                                   {1, 2, 2.0F},
                                                   {2, 3, 0.5F},
                                                   {0, 3, 4.0F},
                                                   {4, 5, 1.0F},
                                                   {5, 6, 1.0F},
                                                   {4, 6, 3.0F}});
  const GeodesicField field = compute_geodesic_field(g, {0, 6});
  const std::vector<double> expected = {0.0, 1.0, 3.0, 3.5, 2.0, 1.0, 0.0, kInf};
  for (std::size_t v = 0; v < 8; ++v) EXPECT_DOUBLE_EQ(field.distance[v], expected[v]) << v;
  const std::vector<std::uint32_t> pred = {kNoVertex, 0, 1, 2, 5, 6, kNoVertex, kNoVertex};
  EXPECT_EQ(field.predecessor, pred);
  expect_tree_consistent(g, field, {0, 0, 0, 0, 6, 6, 6, kNoVertex});
  ASSERT_EQ(field.farthest.size(), 2u);
  EXPECT_EQ(field.farthest[0], 3u);
  EXPECT_EQ(field.farthest[1], 4u);

  // The same graph compared against Floyd-Warshall.
  const auto all = floyd_warshall(g);
  for (std::size_t v = 0; v < 4; ++v) EXPECT_DOUBLE_EQ(field.distance[v], all[0][v]);
  for (std::size_t v = 4; v < 7; ++v) EXPECT_DOUBLE_EQ(field.distance[v], all[6][v]);
}

TEST(ComputeGeodesicField, TwoSourcesInOneComponentSplitIt) {
  // A path 0..9 with unit edges and sources at both ends: each vertex joins the nearer one.
  std::vector<Edge> edges;
  for (std::uint32_t i = 0; i + 1 < 10; ++i) edges.push_back({i, i + 1, 1.0F});
  const NeighborhoodGraph g = graph_from_edges(10, edges);
  const GeodesicField field = compute_geodesic_field(g, {0, 9});
  for (std::uint32_t v = 0; v < 10; ++v) {
    EXPECT_DOUBLE_EQ(field.distance[v], std::min<double>(v, 9 - v)) << v;
  }
  std::vector<std::uint32_t> root(10);
  for (std::uint32_t v = 0; v < 10; ++v) root[v] = v < 5 ? 0 : 9;
  expect_tree_consistent(g, field, root);
  ASSERT_EQ(field.farthest.size(), 2u);
  EXPECT_EQ(field.farthest[0], 4u);
  EXPECT_EQ(field.farthest[1], 5u);
}

TEST(ComputeGeodesicField, FarthestIsTheMaxDistanceVertexPerSource) {
  for (std::uint64_t seed : {11u, 12u}) {
    const PointCloud cloud = random_cloud(200, seed);
    const NeighborhoodGraph g = build_neighborhood_graph(cloud, 4, 4, 4);
    const GraphComponents components = find_connected_components(g);
    std::vector<std::uint32_t> sources(components.count(), kNoVertex);
    for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
      if (sources[components.label[v]] == kNoVertex) sources[components.label[v]] = v;
    }
    const GeodesicField field = compute_geodesic_field(g, sources);
    ASSERT_EQ(field.farthest.size(), sources.size());
    for (std::size_t c = 0; c < sources.size(); ++c) {
      double best = -1.0;
      for (std::uint32_t v = 0; v < g.vertex_count(); ++v) {
        if (components.label[v] == c) best = std::max(best, field.distance[v]);
      }
      const std::uint32_t f = field.farthest[c];
      EXPECT_EQ(components.label[f], c);
      EXPECT_EQ(field.distance[f], best);
    }
  }
}

TEST(ComputeGeodesicField, FarthestTieGoesToTheSmallestIndex) {
  // Source 2 in the middle of the path 0-1-2-3-4: 0 and 4 are both at distance 2.
  // geodesic_field.hpp says "the vertex settled last ... ties broken by index"; Dijkstra settles
  // 0 before 4 (ties pop by index), so "settled last" would be 4, but the implementation keeps
  // the first maximum in index order, 0. This pins the implemented, deterministic choice (the
  // header's wording is ambiguous; reported).
  const NeighborhoodGraph g =
      graph_from_edges(5, {{0, 1, 1.0F}, {1, 2, 1.0F}, {2, 3, 1.0F}, {3, 4, 1.0F}});
  const GeodesicField field = compute_geodesic_field(g, {2});
  EXPECT_EQ(field.farthest, (std::vector<std::uint32_t>{0}));
}

TEST(ComputeGeodesicField, LoneSourceIsItsOwnFarthest) {
  const NeighborhoodGraph g = graph_from_edges(3, {{0, 1, 1.0F}});
  const GeodesicField field = compute_geodesic_field(g, {0, 2});
  EXPECT_EQ(field.farthest, (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(field.distance[2], 0.0);
  EXPECT_EQ(field.predecessor[2], kNoVertex);
}

TEST(ComputeGeodesicField, GridWithTiesIsDeterministic) {
  // A 12 x 12 grid, unit edges: many shortest paths of equal length.
  const std::uint32_t side = 12;
  std::vector<Edge> edges;
  for (std::uint32_t r = 0; r < side; ++r) {
    for (std::uint32_t c = 0; c < side; ++c) {
      const std::uint32_t v = r * side + c;
      if (c + 1 < side) edges.push_back({v, v + 1, 1.0F});
      if (r + 1 < side) edges.push_back({v, v + side, 1.0F});
    }
  }
  const NeighborhoodGraph g = graph_from_edges(side * side, edges);
  const GeodesicField first = compute_geodesic_field(g, {0});
  const GeodesicField second = compute_geodesic_field(g, {0});
  EXPECT_EQ(first.predecessor, second.predecessor);
  EXPECT_EQ(first.distance, second.distance);
  EXPECT_EQ(first.farthest, second.farthest);
  for (std::uint32_t r = 0; r < side; ++r) {
    for (std::uint32_t c = 0; c < side; ++c) {
      EXPECT_EQ(first.distance[r * side + c], static_cast<double>(r + c));
    }
  }
  std::vector<std::uint32_t> root(side * side, 0);
  expect_tree_consistent(g, first, root);
  EXPECT_EQ(first.farthest[0], side * side - 1);
  // Ties broken by index: vertex (1, 1) = 13 is first reached from (0, 1) = 1, which is
  // settled before (1, 0) = 12.
  EXPECT_EQ(first.predecessor[side + 1], 1u);
}

TEST(ComputeGeodesicField, SourceOutOfRangeThrows) {
  const NeighborhoodGraph g = graph_from_edges(3, {{0, 1, 1.0F}, {1, 2, 1.0F}});
  EXPECT_THROW(compute_geodesic_field(g, {3}), Error);
}

TEST(ComputeGeodesicField, NoSourcesLeavesEverythingUnreachable) {
  const NeighborhoodGraph g = graph_from_edges(3, {{0, 1, 1.0F}, {1, 2, 1.0F}});
  const GeodesicField field = compute_geodesic_field(g, {});
  for (double d : field.distance) EXPECT_EQ(d, kInf);
  for (std::uint32_t p : field.predecessor) EXPECT_EQ(p, kNoVertex);
  EXPECT_TRUE(field.farthest.empty());
}

}  // namespace
}  // namespace geoskel
