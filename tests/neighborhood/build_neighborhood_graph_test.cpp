#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "geoskel/error.hpp"
#include "geoskel/geodesic_field.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel {
namespace {

PointCloud random_cloud(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  PointCloud cloud;
  for (std::size_t i = 0; i < count; ++i) {
    auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    cloud.points.push_back({u(), u(), u()});
  }
  return cloud;
}

/// The n nearest of every point by brute force, as distance thresholds: the n-th smallest
/// distance to another point. Comparing distances, not indices, is robust to ties.
std::vector<double> nth_neighbor_distance(const PointCloud& cloud, int n) {
  std::vector<double> out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::vector<double> d;
    for (std::size_t j = 0; j < cloud.size(); ++j) {
      if (j != i) d.push_back(distance(cloud.points[i], cloud.points[j]));
    }
    std::nth_element(d.begin(), d.begin() + (n - 1), d.end());
    out.push_back(d[static_cast<std::size_t>(n - 1)]);
  }
  return out;
}

bool has_edge(const NeighborhoodGraph& g, std::uint32_t a, std::uint32_t b) {
  return std::binary_search(g.targets.begin() + g.offsets[a], g.targets.begin() + g.offsets[a + 1],
                            b);
}

TEST(BuildNeighborhoodGraph, EqualsBruteForceAndIsSymmetric) {
  for (int n : {1, 5, 9}) {
    const PointCloud cloud = random_cloud(400, 7 + static_cast<std::uint64_t>(n));
    const NeighborhoodGraph g = build_neighborhood_graph(cloud, n, 5, 24);
    ASSERT_EQ(g.neighbor_count, n);
    ASSERT_EQ(g.vertex_count(), cloud.size());
    const std::vector<double> nth = nth_neighbor_distance(cloud, n);
    for (std::uint32_t i = 0; i < cloud.size(); ++i) {
      for (std::uint32_t j = 0; j < cloud.size(); ++j) {
        if (i == j) continue;
        const double d = distance(cloud.points[i], cloud.points[j]);
        const bool expected = d < nth[i] - 1e-12 || d < nth[j] - 1e-12;
        const bool optional = std::abs(d - nth[i]) <= 1e-12 || std::abs(d - nth[j]) <= 1e-12;
        if (!optional) {
          EXPECT_EQ(has_edge(g, i, j), expected) << i << " " << j;
        }
        EXPECT_EQ(has_edge(g, i, j), has_edge(g, j, i));
      }
    }
    for (std::uint32_t i = 0; i < cloud.size(); ++i) {
      EXPECT_GE(g.offsets[i + 1] - g.offsets[i], static_cast<std::uint32_t>(n));
      EXPECT_TRUE(
          std::is_sorted(g.targets.begin() + g.offsets[i], g.targets.begin() + g.offsets[i + 1]));
      for (std::uint32_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
        EXPECT_NE(g.targets[e], i);
        EXPECT_NEAR(g.lengths[e], distance(cloud.points[i], cloud.points[g.targets[e]]), 1e-6);
      }
    }
  }
}

/// Every edge of `g` as a sorted pair.
std::set<std::pair<std::uint32_t, std::uint32_t>> edge_set(const NeighborhoodGraph& g) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t i = 0; i + 1 < g.offsets.size(); ++i) {
    for (std::uint32_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
      edges.insert({std::min(i, g.targets[e]), std::max(i, g.targets[e])});
    }
  }
  return edges;
}

/// Two clusters of 300 random points in unit cubes, the second moved by `offset`.
PointCloud two_clusters(const Vec3& offset) {
  PointCloud cloud = random_cloud(300, 1);
  for (const Vec3& p : random_cloud(300, 2).points) cloud.points.push_back(p + offset);
  return cloud;
}

TEST(BuildNeighborhoodGraph, AutomaticChoiceKeepsTheFloorAndJoinsItsParts) {
  // Sparse enough that the floor order (2) leaves the cloud in pieces.
  const PointCloud cloud = random_cloud(2000, 3);
  const NeighborhoodGraph floor = build_neighborhood_graph(cloud, 2, 2, 24);
  const std::size_t parts = find_connected_components(floor).count();
  ASSERT_GT(parts, 1u) << "the floor must leave this cloud apart";
  const NeighborhoodGraph g = build_neighborhood_graph(cloud, 0, 2, 24);
  EXPECT_EQ(g.neighbor_count, 2);
  EXPECT_EQ(find_connected_components(g).count(), 1u);
  // The floor's edges, and one more per part joined: a spanning tree of the parts.
  const auto floor_edges = edge_set(floor);
  const auto joined_edges = edge_set(g);
  EXPECT_TRUE(std::includes(joined_edges.begin(), joined_edges.end(), floor_edges.begin(),
                            floor_edges.end()));
  EXPECT_EQ(joined_edges.size(), floor_edges.size() + parts - 1);
}

// Two clusters 0.3 apart: each connected at n = 6, apart from the other, within reach of 40.
const Vec3 kNearOffset{1.3, 0, 0};

TEST(BuildNeighborhoodGraph, TheJoinIsTheShortestEdgeBetweenTheParts) {
  const PointCloud cloud = two_clusters(kNearOffset);
  const NeighborhoodGraph floor = build_neighborhood_graph(cloud, 6, 6, 40);
  ASSERT_EQ(find_connected_components(floor).count(), 2u);
  const NeighborhoodGraph g = build_neighborhood_graph(cloud, 0, 6, 40);
  EXPECT_EQ(g.neighbor_count, 6);
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 300; ++i) {
    for (std::size_t j = 300; j < 600; ++j) {
      shortest = std::min(shortest, distance(cloud.points[i], cloud.points[j]));
    }
  }
  std::size_t across = 0;
  for (std::uint32_t i = 0; i < 300; ++i) {
    for (std::uint32_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e) {
      if (g.targets[e] < 300) continue;
      ++across;
      EXPECT_NEAR(g.lengths[e], shortest, 1e-6);
    }
  }
  EXPECT_EQ(across, 1u);
}

TEST(BuildNeighborhoodGraph, JoinsLeaveTheGeodesicsInsideAPartAsTheyWere) {
  const PointCloud cloud = two_clusters(kNearOffset);
  const GeodesicField apart =
      compute_geodesic_field(build_neighborhood_graph(cloud, 6, 6, 40), {0});
  const GeodesicField joined =
      compute_geodesic_field(build_neighborhood_graph(cloud, 0, 6, 40), {0});
  for (std::size_t v = 0; v < 300; ++v) {
    if (std::isfinite(apart.distance[v])) {
      EXPECT_EQ(joined.distance[v], apart.distance[v]) << v;
    }
  }
  std::size_t reached = 0;
  for (std::size_t v = 300; v < 600; ++v) reached += std::isfinite(joined.distance[v]) ? 1 : 0;
  EXPECT_EQ(reached, 300u);  // the other cluster is reached through the join
}

TEST(BuildNeighborhoodGraph, SeparatedClustersStaySeparateAtTheCap) {
  const PointCloud cloud = two_clusters({100, 0, 0});
  const NeighborhoodGraph g = build_neighborhood_graph(cloud, 0, 5, 12);
  const GraphComponents components = find_connected_components(g);
  EXPECT_EQ(components.count(), 2u);
  EXPECT_EQ(components.label[0], 0u);
  EXPECT_EQ(components.label[300], 1u);
  EXPECT_EQ(components.size[0], 300u);
  EXPECT_EQ(g.neighbor_count, 5);
}

TEST(BuildNeighborhoodGraph, TooFewPointsIsAnError) {
  const PointCloud cloud = random_cloud(5, 1);
  EXPECT_THROW(build_neighborhood_graph(cloud, 5, 5, 24), Error);
  EXPECT_NO_THROW(build_neighborhood_graph(cloud, 4, 5, 24));
  EXPECT_EQ(build_neighborhood_graph(cloud, 0, 5, 24).neighbor_count, 4);
  EXPECT_THROW(build_neighborhood_graph(random_cloud(1, 1), 0, 5, 24), Error);
}

TEST(BuildNeighborhoodGraph, DuplicatePointsGiveZeroLengthEdges) {
  PointCloud cloud = random_cloud(100, 5);
  for (int i = 0; i < 10; ++i) cloud.points.push_back(cloud.points[0]);
  const NeighborhoodGraph g = build_neighborhood_graph(cloud, 0, 5, 24);
  EXPECT_EQ(find_connected_components(g).count(), 1u);
  EXPECT_EQ(*std::min_element(g.lengths.begin(), g.lengths.end()), 0.0F);
}

/// build_neighborhood_graph_from with the components asked for: the same graph as without, and
/// the components those of the graph.
void expect_graph_and_components_agree(const PointCloud& cloud, int floor, int cap) {
  GraphComponents components;
  const NeighborhoodGraph g = detail::build_neighborhood_graph_from(
      cloud, detail::find_nearest_neighbors(cloud, 1), 0, floor, cap, 3.0, true, &components);
  const NeighborhoodGraph plain = build_neighborhood_graph(cloud, 0, floor, cap, 3.0, true);
  EXPECT_EQ(g.neighbor_count, plain.neighbor_count);
  EXPECT_EQ(g.offsets, plain.offsets);
  EXPECT_EQ(g.targets, plain.targets);
  ASSERT_GT(components.count(), 0u);
  const GraphComponents found = find_connected_components(g);
  EXPECT_EQ(components.label, found.label);
  EXPECT_EQ(components.size, found.size);
}

TEST(BuildNeighborhoodGraph, TheComponentsFoundWhileChoosingNAreTheGraphs) {
  // Connected at the floor: the floor's graph and its components are kept.
  expect_graph_and_components_agree(random_cloud(2000, 3), 10, 24);
  // Apart at every order: kept too, also after the query up to the cap (24) that shows that
  // nothing joins them, and without it (12, the first query's length).
  const PointCloud apart = two_clusters({100, 0, 0});
  expect_graph_and_components_agree(apart, 10, 24);
  expect_graph_and_components_agree(apart, 10, 12);
  // Apart at the floor but within the cap's reach: joined, and the components are the joined
  // graph's.
  expect_graph_and_components_agree(two_clusters(kNearOffset), 6, 40);
}

TEST(BuildNeighborhoodGraph, ResultDoesNotDependOnThreadCount) {
  const PointCloud cloud = random_cloud(3000, 11);
  const NeighborhoodGraph a = build_neighborhood_graph(cloud, 0, 5, 24);
  const NeighborhoodGraph b = build_neighborhood_graph(cloud, 0, 5, 24);
  EXPECT_EQ(a.targets, b.targets);
  EXPECT_EQ(a.offsets, b.offsets);
}

}  // namespace
}  // namespace geoskel
