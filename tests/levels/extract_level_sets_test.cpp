#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/sections.hpp"

namespace geoskel {
namespace {

/// Points on the x axis at the given positions, with a path graph joining runs of consecutive
/// points; a run ends before each index in `breaks`.
struct Line {
  PointCloud cloud;
  NeighborhoodGraph graph;
};

Line path_line(const std::vector<double>& xs, const std::vector<std::size_t>& breaks = {}) {
  Line line;
  for (double x : xs) line.cloud.points.push_back({x, 0.0, 0.0});
  const std::size_t n = xs.size();
  auto linked = [&](std::size_t a) {
    return a + 1 < n && std::find(breaks.begin(), breaks.end(), a + 1) == breaks.end();
  };
  line.graph.neighbor_count = 1;
  line.graph.offsets.push_back(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && linked(i - 1)) {
      line.graph.targets.push_back(static_cast<std::uint32_t>(i - 1));
      line.graph.lengths.push_back(static_cast<float>(std::abs(xs[i] - xs[i - 1])));
    }
    if (linked(i)) {
      line.graph.targets.push_back(static_cast<std::uint32_t>(i + 1));
      line.graph.lengths.push_back(static_cast<float>(std::abs(xs[i + 1] - xs[i])));
    }
    line.graph.offsets.push_back(static_cast<std::uint32_t>(line.graph.targets.size()));
  }
  return line;
}

std::vector<double> uniform_positions(std::size_t count, double spacing, double start = 0.0) {
  std::vector<double> xs;
  for (std::size_t i = 0; i < count; ++i) xs.push_back(start + spacing * static_cast<double>(i));
  return xs;
}

TEST(LevelValues, UniformOverAlphaBeta) {
  const std::vector<double> v = level_values(10.0, 0.5, {5, 0.1, 0.9});
  ASSERT_EQ(v.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(v[i], 1.0 + 2.0 * static_cast<double>(i), 1e-12) << i;
  }
  const double dmax = 7.3;
  const std::vector<double> w = level_values(dmax, 1.0, {9, 0.03, 0.97});
  ASSERT_EQ(w.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_NEAR(w[i], 0.03 * dmax + static_cast<double>(i) * (0.97 - 0.03) * dmax / 8.0, 1e-12);
  }
}

TEST(LevelValues, ZeroCountUsesRoundedPaperRule) {
  EXPECT_EQ(level_values(10.0, 0.5, {0, 0.1, 0.9}).size(), 20u);
  EXPECT_EQ(level_values(10.0, 3.0, {0, 0.1, 0.9}).size(), 3u);    // 3.33
  EXPECT_EQ(level_values(10.0, 2.7, {0, 0.1, 0.9}).size(), 4u);    // 3.70
  EXPECT_EQ(level_values(10.0, 4.0, {0, 0.1, 0.9}).size(), 3u);    // 2.5 rounds away from 0
  EXPECT_EQ(level_values(10.0, 100.0, {0, 0.1, 0.9}).size(), 1u);  // 0.1 -> at least one
  EXPECT_EQ(level_values(10.0, 0.0, {0, 0.1, 0.9}).size(), 1u);    // no edges: one level
  const std::vector<double> v = level_values(10.0, 3.0, {0, 0.1, 0.9});
  EXPECT_NEAR(v[0], 1.0, 1e-12);
  EXPECT_NEAR(v[1], 5.0, 1e-12);
  EXPECT_NEAR(v[2], 9.0, 1e-12);
}

TEST(LevelValues, PaperRuleIsCapped) {
  // d_max / mean edge = 1e12: capped at a million levels per component.
  EXPECT_EQ(level_values(1e9, 1e-3, {0, 0.1, 0.9}).size(), 1000000u);
}

TEST(LevelValues, OneLevelIsTheMidpoint) {
  const std::vector<double> v = level_values(8.0, 1.0, {1, 0.25, 0.75});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0], 4.0, 1e-12);
  const std::vector<double> w = level_values(8.0, 1.0, {1, 0.0, 0.5});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NEAR(w[0], 2.0, 1e-12);
}

TEST(LevelValues, NoDistanceGivesNoLevels) {
  EXPECT_TRUE(level_values(0.0, 1.0, {5, 0.1, 0.9}).empty());
  EXPECT_TRUE(level_values(0.0, 1.0, {0, 0.1, 0.9}).empty());
  EXPECT_TRUE(level_values(-1.0, 1.0, {5, 0.1, 0.9}).empty());
  EXPECT_TRUE(level_values(std::numeric_limits<double>::infinity(), 1.0, {5, 0.1, 0.9}).empty());
}

/// Checks every level of a line whose source is at x = xs[source] and distances grow along
/// the line: one crossing per level, on the edge spanning the level, at x = source x +/- d_i.
void expect_exact_line_crossings(const std::vector<double>& xs, std::uint32_t source,
                                 const LevelSpacing& spacing, std::size_t expected_levels) {
  const Line line = path_line(xs);
  const GraphComponents components = find_connected_components(line.graph);
  const GeodesicField field = compute_geodesic_field(line.graph, {source});
  const LevelSets sets = extract_level_sets(line.graph, field, components, spacing);
  // d_max from the field: the graph's float lengths, summed in double.
  const double dmax = *std::max_element(field.distance.begin(), field.distance.end());
  EXPECT_NEAR(dmax, std::abs(xs.back() - xs.front()), 1e-5 * dmax);
  ASSERT_EQ(sets.level_count(), expected_levels);
  ASSERT_EQ(sets.offsets.size(), expected_levels + 1);
  EXPECT_EQ(sets.component_first_level,
            (std::vector<std::uint32_t>{0, static_cast<std::uint32_t>(expected_levels)}));
  const double sign = source == 0 ? 1.0 : -1.0;
  for (std::size_t l = 0; l < expected_levels; ++l) {
    const double value = expected_levels == 1
                             ? 0.5 * (spacing.alpha + spacing.beta) * dmax
                             : spacing.alpha * dmax + static_cast<double>(l) *
                                                          (spacing.beta - spacing.alpha) * dmax /
                                                          static_cast<double>(expected_levels - 1);
    EXPECT_NEAR(sets.values[l], value, 1e-12);
    EXPECT_EQ(sets.level_component[l], 0u);
    ASSERT_EQ(sets.offsets[l + 1] - sets.offsets[l], 1u) << "level " << l;
    const Crossing& c = sets.crossings[sets.offsets[l]];
    // The edge of the line spanning the value: the first point (walking away from the source)
    // at distance >= value.
    const double target_x = xs[source] + sign * sets.values[l];
    std::size_t upper = source;
    while (field.distance[upper] < sets.values[l]) upper = source == 0 ? upper + 1 : upper - 1;
    const std::size_t lower = source == 0 ? upper - 1 : upper + 1;
    const double t_exact =
        (sets.values[l] - field.distance[lower]) / (field.distance[upper] - field.distance[lower]);
    EXPECT_EQ(c.lower, lower) << "level " << l;
    EXPECT_EQ(c.upper, upper) << "level " << l;
    EXPECT_NEAR(c.t, t_exact, 1e-6) << "level " << l;
    EXPECT_NEAR(c.t, (target_x - xs[lower]) / (xs[upper] - xs[lower]), 1e-4) << "level " << l;
    EXPECT_NEAR(c.edge_length, std::abs(xs[upper] - xs[lower]), 1e-6);
    const Vec3 p = crossing_position(line.cloud, c);
    EXPECT_NEAR(p.x, target_x, 1e-5 * (1.0 + std::abs(target_x))) << "level " << l;
    EXPECT_EQ(p.y, 0.0);
    EXPECT_EQ(p.z, 0.0);
    EXPECT_EQ(sets.find_crossing(static_cast<std::uint32_t>(l), c.lower, c.upper), sets.offsets[l]);
  }
}

TEST(ExtractLevelSets, PathGraphCrossingsAreExact) {
  // Levels 1, 3, 5, 7, 9 fall exactly on vertices: the crossing is on the edge below, t = 1.
  expect_exact_line_crossings(uniform_positions(21, 0.5), 0, {5, 0.1, 0.9}, 5);
  // Levels between vertices.
  expect_exact_line_crossings(uniform_positions(21, 0.5), 0, {7, 0.13, 0.91}, 7);
  expect_exact_line_crossings(uniform_positions(21, 0.5), 0, {1, 0.2, 0.5}, 1);
  // The paper's rule: d_max / mean edge = 10 / 0.5 = 20 levels.
  expect_exact_line_crossings(uniform_positions(21, 0.5), 0, {0, 0.03, 0.97}, 20);
  // Uneven spacing, x_i = 0.05 i^2.
  std::vector<double> xs;
  for (int i = 0; i < 30; ++i) xs.push_back(0.05 * i * i);
  expect_exact_line_crossings(xs, 0, {17, 0.05, 0.95}, 17);
  // Source at the far end: lower has the larger index.
  expect_exact_line_crossings(uniform_positions(21, 0.5, -3.0), 20, {6, 0.1, 0.9}, 6);
}

TEST(ExtractLevelSets, TwoComponentsGetTheirOwnLevelRanges) {
  // Component 0: 21 points, spacing 0.5 (d_max 10). Component 1: 9 points (d_max 4).
  std::vector<double> xs = uniform_positions(21, 0.5);
  const std::vector<double> second = uniform_positions(9, 0.5, 100.0);
  xs.insert(xs.end(), second.begin(), second.end());
  const Line line = path_line(xs, {21});
  const GraphComponents components = find_connected_components(line.graph);
  ASSERT_EQ(components.count(), 2u);
  // Sources: component 0 at its start, component 1 at its end (vertex 29).
  const GeodesicField field = compute_geodesic_field(line.graph, {0, 29});
  const LevelSets sets = extract_level_sets(line.graph, field, components, {0, 0.1, 0.9});
  // Mean edge length 0.5 for both: 20 and 8 levels.
  ASSERT_EQ(sets.level_count(), 28u);
  EXPECT_EQ(sets.component_first_level, (std::vector<std::uint32_t>{0, 20, 28}));
  for (std::size_t l = 0; l < 28; ++l) {
    const bool first = l < 20;
    EXPECT_EQ(sets.level_component[l], first ? 0u : 1u);
    const double dmax = first ? 10.0 : 4.0;
    const std::size_t i = first ? l : l - 20;
    const std::size_t k = first ? 20 : 8;
    const double value =
        0.1 * dmax + static_cast<double>(i) * 0.8 * dmax / static_cast<double>(k - 1);
    EXPECT_NEAR(sets.values[l], value, 1e-12) << l;
    ASSERT_EQ(sets.offsets[l + 1] - sets.offsets[l], 1u) << l;
    const Crossing& c = sets.crossings[sets.offsets[l]];
    const Vec3 p = crossing_position(line.cloud, c);
    const double expected_x = first ? value : 104.0 - value;
    EXPECT_NEAR(p.x, expected_x, 1e-4) << l;
    EXPECT_EQ(components.label[c.lower], sets.level_component[l]);
    EXPECT_EQ(components.label[c.upper], sets.level_component[l]);
  }
  // With a fixed k, each component gets k levels.
  const LevelSets fixed = extract_level_sets(line.graph, field, components, {3, 0.1, 0.9});
  EXPECT_EQ(fixed.component_first_level, (std::vector<std::uint32_t>{0, 3, 6}));
  EXPECT_NEAR(fixed.values[1], 5.0, 1e-12);
  EXPECT_NEAR(fixed.values[4], 2.0, 1e-12);
}

TEST(ExtractLevelSets, ComponentWithoutSourceOrExtentHasNoLevels) {
  // Component 1 is a single vertex: d_max = 0, no levels. Component 2 has no source.
  std::vector<double> xs = uniform_positions(11, 1.0);
  xs.push_back(50.0);
  xs.push_back(60.0);
  xs.push_back(61.0);
  const Line line = path_line(xs, {11, 12});
  const GraphComponents components = find_connected_components(line.graph);
  ASSERT_EQ(components.count(), 3u);
  const GeodesicField field = compute_geodesic_field(line.graph, {0, 11});
  const LevelSets sets = extract_level_sets(line.graph, field, components, {4, 0.1, 0.9});
  EXPECT_EQ(sets.component_first_level, (std::vector<std::uint32_t>{0, 4, 4, 4}));
  EXPECT_EQ(sets.crossings.size(), 4u);
}

/// A random kNN graph with distances from one vertex: many crossings per level.
struct RandomSetup {
  PointCloud cloud;
  NeighborhoodGraph graph;
  GraphComponents components;
  GeodesicField field;
};

RandomSetup random_setup(std::uint64_t seed) {
  RandomSetup s;
  std::mt19937_64 rng(seed);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (int i = 0; i < 300; ++i) s.cloud.points.push_back({u(), u(), 0.2 * u()});
  s.graph = build_neighborhood_graph(s.cloud, 6, 6, 6);
  s.components = find_connected_components(s.graph);
  std::vector<std::uint32_t> sources(s.components.count(), kNoVertex);
  for (std::uint32_t v = 0; v < s.cloud.size(); ++v) {
    if (sources[s.components.label[v]] == kNoVertex) sources[s.components.label[v]] = v;
  }
  s.field = compute_geodesic_field(s.graph, sources);
  return s;
}

TEST(ExtractLevelSets, EveryCrossingEdgeOnceSortedAndBracketing) {
  const RandomSetup s = random_setup(5);
  const LevelSets sets = extract_level_sets(s.graph, s.field, s.components, {15, 0.05, 0.95});
  ASSERT_EQ(sets.level_count(), 15u * s.components.count());
  ASSERT_EQ(sets.offsets.back(), sets.crossings.size());
  std::size_t total = 0;
  for (std::uint32_t l = 0; l < sets.level_count(); ++l) {
    const double value = sets.values[l];
    // Brute force: the upward edges of the level's component that span the value.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> expected;
    for (std::uint32_t u = 0; u < s.graph.vertex_count(); ++u) {
      if (s.components.label[u] != sets.level_component[l]) continue;
      for (std::uint32_t e = s.graph.offsets[u]; e < s.graph.offsets[u + 1]; ++e) {
        const std::uint32_t v = s.graph.targets[e];
        if (s.field.distance[u] < value && value <= s.field.distance[v]) {
          expected.emplace_back(u, v);
        }
      }
    }
    std::sort(expected.begin(), expected.end());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> got;
    for (std::uint32_t i = sets.offsets[l]; i < sets.offsets[l + 1]; ++i) {
      const Crossing& c = sets.crossings[i];
      got.emplace_back(c.lower, c.upper);
      const double dl = s.field.distance[c.lower];
      const double du = s.field.distance[c.upper];
      EXPECT_LT(dl, value);
      EXPECT_LE(value, du);
      EXPECT_NEAR(c.t, (value - dl) / (du - dl), 1e-6);
      EXPECT_GT(c.t, 0.0F);
      EXPECT_LE(c.t, 1.0F);
    }
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end())) << "level " << l;
    EXPECT_EQ(got, expected) << "level " << l;
    EXPECT_FALSE(got.empty()) << "level " << l;
    total += got.size();
  }
  EXPECT_EQ(total, sets.crossings.size());
  for (std::size_t l = 0; l + 1 < sets.level_count(); ++l) {
    if (sets.level_component[l] == sets.level_component[l + 1]) {
      EXPECT_LT(sets.values[l], sets.values[l + 1]);
    }
  }
}

TEST(ExtractLevelSets, FindCrossingFindsEachAndOnlyCrossings) {
  const RandomSetup s = random_setup(9);
  const LevelSets sets = extract_level_sets(s.graph, s.field, s.components, {8, 0.05, 0.95});
  for (std::uint32_t l = 0; l < sets.level_count(); ++l) {
    for (std::uint32_t i = sets.offsets[l]; i < sets.offsets[l + 1]; ++i) {
      EXPECT_EQ(sets.find_crossing(l, sets.crossings[i].lower, sets.crossings[i].upper), i);
    }
    for (std::uint32_t u = 0; u < s.graph.vertex_count(); ++u) {
      for (std::uint32_t e = s.graph.offsets[u]; e < s.graph.offsets[u + 1]; ++e) {
        const std::uint32_t v = s.graph.targets[e];
        const bool crosses = s.components.label[u] == sets.level_component[l] &&
                             s.field.distance[u] < sets.values[l] &&
                             sets.values[l] <= s.field.distance[v];
        if (!crosses) {
          EXPECT_EQ(sets.find_crossing(l, u, v), kNoVertex) << l << " " << u << " " << v;
        }
      }
    }
    // A pair that is not even an edge.
    EXPECT_EQ(sets.find_crossing(l, 0, 0), kNoVertex);
  }
}

}  // namespace
}  // namespace geoskel
