#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/sections.hpp"
#include "sections/level_partition.hpp"
#include "stage_fixtures.hpp"

namespace geoskel {
namespace {

/// A path graph over `count` points spaced 0.5 on the x axis; a run ends before each break.
NeighborhoodGraph path_graph(std::size_t count, const std::vector<std::size_t>& breaks = {}) {
  auto linked = [&](std::size_t a) {
    return a + 1 < count && std::find(breaks.begin(), breaks.end(), a + 1) == breaks.end();
  };
  NeighborhoodGraph g;
  g.neighbor_count = 1;
  g.offsets.push_back(0);
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0 && linked(i - 1)) {
      g.targets.push_back(static_cast<std::uint32_t>(i - 1));
      g.lengths.push_back(0.5F);
    }
    if (linked(i)) {
      g.targets.push_back(static_cast<std::uint32_t>(i + 1));
      g.lengths.push_back(0.5F);
    }
    g.offsets.push_back(static_cast<std::uint32_t>(g.targets.size()));
  }
  return g;
}

struct PathSetup {
  PointCloud cloud;
  NeighborhoodGraph graph;
  GraphComponents components;
  GeodesicField field;
  LevelSets levels;
};

PathSetup path_setup(std::size_t count, const std::vector<std::uint32_t>& sources,
                     const LevelSpacing& spacing, const std::vector<std::size_t>& breaks = {}) {
  PathSetup s;
  for (std::size_t i = 0; i < count; ++i)
    s.cloud.points.push_back({0.5 * static_cast<double>(i), 0, 0});
  s.graph = path_graph(count, breaks);
  s.components = find_connected_components(s.graph);
  s.field = compute_geodesic_field(s.graph, sources);
  s.levels = extract_level_sets(s.graph, s.field, s.components, spacing);
  return s;
}

TEST(PartitionByGraphBand, PathFromAnEndOnePiecePerLevel) {
  const PathSetup s = path_setup(21, {0}, {6, 0.1, 0.9});
  std::vector<std::uint32_t> counts;
  const auto labels = detail::partition_by_graph_band(s.cloud, s.graph, s.components, s.field,
                                                      s.levels, 2.0, true, counts);
  ASSERT_EQ(labels.size(), 6u);
  ASSERT_EQ(counts.size(), 6u);
  for (std::size_t l = 0; l < 6; ++l) {
    EXPECT_EQ(counts[l], 1u);
    EXPECT_EQ(labels[l], (std::vector<std::uint32_t>{0}));
  }
}

TEST(PartitionByGraphBand, BandWidthDecidesWhetherTwoSidesJoin) {
  // Source in the middle of the path: every level crosses both halves, 2 x value apart
  // through the source. Levels 1.1, 2.1, 3.1, 4.1 (d_max 5), none on a band's edge.
  const PathSetup s = path_setup(21, {10}, {4, 0.22, 0.82});
  ASSERT_EQ(s.levels.level_count(), 4u);
  std::vector<std::uint32_t> counts;
  // Half-width 2 x 0.5 = 1 < the distance 1.1 from the lowest level down to the source: the
  // bands of the two sides never meet.
  auto labels = detail::partition_by_graph_band(s.cloud, s.graph, s.components, s.field, s.levels,
                                                2.0, true, counts);
  for (std::size_t l = 0; l < 4; ++l) {
    ASSERT_EQ(s.levels.offsets[l + 1] - s.levels.offsets[l], 2u);
    EXPECT_EQ(counts[l], 2u) << l;
    EXPECT_EQ(labels[l], (std::vector<std::uint32_t>{0, 1})) << l;
  }
  // Half-width 5 reaches the source from every level: one band, one piece.
  labels = detail::partition_by_graph_band(s.cloud, s.graph, s.components, s.field, s.levels, 10.0,
                                           true, counts);
  for (std::size_t l = 0; l < 4; ++l) {
    EXPECT_EQ(counts[l], 1u) << l;
    EXPECT_EQ(labels[l], (std::vector<std::uint32_t>{0, 0})) << l;
  }
  // Half-width 2.5 (cut 5): the bands of levels 1.1 and 2.1 hold the source, those of 3.1
  // and 4.1 (d > 0.6) do not.
  labels = detail::partition_by_graph_band(s.cloud, s.graph, s.components, s.field, s.levels, 5.0,
                                           true, counts);
  EXPECT_EQ(counts, (std::vector<std::uint32_t>{1, 1, 2, 2}));
}

TEST(PartitionByGraphBand, CrossingWithoutBandVertexIsItsOwnPiece) {
  // Levels 0.75, 1.75, 2.75, 3.75 lie 0.25 from every vertex; a half-width of 0.05 leaves the
  // bands empty, so each crossing is a section of its own.
  const PathSetup s = path_setup(21, {10}, {4, 0.15, 0.75});
  std::vector<std::uint32_t> counts;
  const auto labels = detail::partition_by_graph_band(s.cloud, s.graph, s.components, s.field,
                                                      s.levels, 0.1, true, counts);
  for (std::size_t l = 0; l < 4; ++l) {
    EXPECT_EQ(counts[l], 2u) << l;
    EXPECT_EQ(labels[l], (std::vector<std::uint32_t>{0, 1})) << l;
  }
}

TEST(PartitionByGraphBand, ComponentsUseTheirOwnLevels) {
  // Two paths: 0..20 from vertex 0 (d_max 10) and 21..30 from vertex 30 (d_max 4.5).
  const PathSetup s = path_setup(31, {0, 30}, {3, 0.1, 0.9}, {21});
  ASSERT_EQ(s.levels.component_first_level, (std::vector<std::uint32_t>{0, 3, 6}));
  std::vector<std::uint32_t> counts;
  const auto labels = detail::partition_by_graph_band(s.cloud, s.graph, s.components, s.field,
                                                      s.levels, 2.0, true, counts);
  EXPECT_EQ(counts, (std::vector<std::uint32_t>(6, 1u)));
  for (const auto& level : labels) EXPECT_EQ(level, (std::vector<std::uint32_t>{0}));
}

TEST(PartitionByGraphBand, TwoArmsOfAUAreTwoPieces) {
  const test::Stages& s = test::u_tubes();
  std::vector<std::uint32_t> counts;
  const auto labels = detail::partition_by_graph_band(s.cloud, s.graph, s.components, s.field,
                                                      s.levels, 2.0, true, counts);
  ASSERT_EQ(labels.size(), s.levels.level_count());
  std::size_t checked = 0;
  for (std::uint32_t l = 0; l < s.levels.level_count(); ++l) {
    ASSERT_EQ(labels[l].size(), s.levels.offsets[l + 1] - s.levels.offsets[l]);
    bool arms_only = true;
    for (std::uint32_t c = s.levels.offsets[l]; c < s.levels.offsets[l + 1]; ++c) {
      const Vec3 p = crossing_position(s.cloud, s.levels.crossings[c]);
      arms_only = arms_only && p.z > 0.5 && p.z < 9.5;
    }
    if (!arms_only) continue;
    ++checked;
    EXPECT_EQ(counts[l], 2u) << "level " << l;
    // Every crossing's label is its arm: label 0 for the arm of the level's first crossing.
    const bool first_right =
        crossing_position(s.cloud, s.levels.crossings[s.levels.offsets[l]]).x > 0.0;
    for (std::uint32_t c = s.levels.offsets[l]; c < s.levels.offsets[l + 1]; ++c) {
      const bool right = crossing_position(s.cloud, s.levels.crossings[c]).x > 0.0;
      EXPECT_EQ(labels[l][c - s.levels.offsets[l]], right == first_right ? 0u : 1u);
    }
  }
  EXPECT_GE(checked, 20u);
}

/// A Y whose arms leave the junction (0, 0, 6) only 30 degrees apart (radius 1, length 10), sparse
/// enough (6,000 points) that the band stays wider than the gap between the arms for a few levels
/// beyond the crotch; source at the stem's base.
const test::Stages& narrow_y() {
  static const test::Stages stages = [] {
    test::SampleOptions options;
    options.point_count = 6000;
    options.seed = 11;
    options.cap_tips = true;
    return test::run_stages(test::sample_tube_surface(
                                test::y_junction(6.0, 10.0, std::numbers::pi / 12.0, 1.0), options),
                            test::lowest_z());
  }();
  return stages;
}

/// The first level above the junction whose crossings fall into two sections.
std::uint32_t first_split_level(const test::Stages& s, const std::vector<std::uint32_t>& counts) {
  for (std::uint32_t l = 0; l < s.levels.level_count(); ++l) {
    if (s.levels.values[l] > 6.0 && counts[l] >= 2) return l;
  }
  return static_cast<std::uint32_t>(s.levels.level_count());
}

/// The band sections at the default cut factor, with or without splitting straddling sections.
struct BandLabels {
  std::vector<std::vector<std::uint32_t>> labels;
  std::vector<std::uint32_t> counts;
};

BandLabels band_labels(const test::Stages& s, bool split_straddling) {
  BandLabels out;
  out.labels = detail::partition_by_graph_band(s.cloud, s.graph, s.components, s.field, s.levels,
                                               2.0, split_straddling, out.counts);
  return out;
}

TEST(PartitionByGraphBand, SplitsASectionThatStraddlesTwoCloseArms) {
  const test::Stages& s = narrow_y();
  const BandLabels merged = band_labels(s, false);
  const BandLabels split = band_labels(s, true);
  const std::uint32_t split_from = first_split_level(s, split.counts);
  ASSERT_LT(split_from, first_split_level(s, merged.counts));
  // The level that split earlier is one section per arm.
  const std::uint32_t l = split_from;
  ASSERT_EQ(split.counts[l], 2u);
  const bool first_right =
      crossing_position(s.cloud, s.levels.crossings[s.levels.offsets[l]]).x > 0.0;
  for (std::uint32_t c = s.levels.offsets[l]; c < s.levels.offsets[l + 1]; ++c) {
    const bool right = crossing_position(s.cloud, s.levels.crossings[c]).x > 0.0;
    EXPECT_EQ(split.labels[l][c - s.levels.offsets[l]], right == first_right ? 0u : 1u)
        << "crossing " << c;
  }
}

TEST(PartitionByGraphBand, LeavesTheRingsOfOneTubeWhole) {
  // Every level of a closed cylinder is one ring (or a cap's disc): nothing to split.
  const test::Stages& s = test::closed_cylinder();
  const BandLabels merged = band_labels(s, false);
  const BandLabels split = band_labels(s, true);
  EXPECT_EQ(split.counts, merged.counts);
  EXPECT_EQ(split.labels, merged.labels);
}

}  // namespace
}  // namespace geoskel
