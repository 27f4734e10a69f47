#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geoskel/params.hpp"
#include "geoskel/sections.hpp"
#include "stage_fixtures.hpp"

namespace geoskel {
namespace {

using test::Stages;

Sections split(const Stages& s, SectionRule rule, double cut_factor = 2.0) {
  return split_sections(s.cloud, s.graph, s.components, s.field, s.levels, rule, cut_factor);
}

double axis_distance(const Vec3& p, double axis_x) { return std::hypot(p.x - axis_x, p.y); }

/// Structural invariants: sections in level order, level_offsets and crossing_section agree,
/// centroid is the mean of the section's crossings, radius the (lower) median distance of the
/// crossings to the section's centre (the fitted circle's, or the centroid).
void expect_consistent(const Stages& s, const Sections& sections) {
  const LevelSets& levels = s.levels;
  ASSERT_EQ(sections.level_offsets.size(), levels.level_count() + 1);
  ASSERT_EQ(sections.crossing_section.size(), levels.crossings.size());
  EXPECT_EQ(sections.level_offsets.front(), 0u);
  EXPECT_EQ(sections.level_offsets.back(), sections.sections.size());
  for (std::uint32_t l = 0; l < levels.level_count(); ++l) {
    ASSERT_LE(sections.level_offsets[l], sections.level_offsets[l + 1]);
    for (std::uint32_t j = sections.level_offsets[l]; j < sections.level_offsets[l + 1]; ++j) {
      EXPECT_EQ(sections.sections[j].level, l);
    }
    // Crossings of level l map into the sections of level l; sections numbered in order of
    // their first crossing.
    std::uint32_t next_new = sections.level_offsets[l];
    for (std::uint32_t c = levels.offsets[l]; c < levels.offsets[l + 1]; ++c) {
      const std::uint32_t sec = sections.crossing_section[c];
      ASSERT_GE(sec, sections.level_offsets[l]);
      ASSERT_LT(sec, sections.level_offsets[l + 1]);
      ASSERT_LE(sec, next_new) << "sections of level " << l << " not in first-crossing order";
      if (sec == next_new) ++next_new;
    }
    EXPECT_EQ(next_new, sections.level_offsets[l + 1]) << "level " << l << " has empty sections";
  }
  std::vector<Vec3> sum(sections.sections.size());
  std::vector<std::uint32_t> count(sections.sections.size(), 0);
  for (std::size_t c = 0; c < levels.crossings.size(); ++c) {
    sum[sections.crossing_section[c]] += crossing_position(s.cloud, levels.crossings[c]);
    ++count[sections.crossing_section[c]];
  }
  std::vector<std::vector<double>> spread(sections.sections.size());
  for (std::size_t c = 0; c < levels.crossings.size(); ++c) {
    const std::uint32_t sec = sections.crossing_section[c];
    spread[sec].push_back(
        distance(crossing_position(s.cloud, levels.crossings[c]), sections.sections[sec].centre));
  }
  for (std::size_t j = 0; j < sections.sections.size(); ++j) {
    const Section& section = sections.sections[j];
    ASSERT_EQ(section.crossing_count, count[j]);
    const Vec3 mean = sum[j] / static_cast<double>(count[j]);
    EXPECT_NEAR(section.centroid.x, mean.x, 1e-9);
    EXPECT_NEAR(section.centroid.y, mean.y, 1e-9);
    EXPECT_NEAR(section.centroid.z, mean.z, 1e-9);
    std::sort(spread[j].begin(), spread[j].end());
    EXPECT_DOUBLE_EQ(section.radius, spread[j][(spread[j].size() - 1) / 2]);
    // A fitted centre stays within one radius of the barycenter (the fit's own guard).
    EXPECT_LE(distance(section.centre, section.centroid), section.radius + 1e-9);
  }
}

/// Levels whose crossings all lie in the straight arms of the U (0.5 < z < 9.5) and in both.
std::vector<std::uint32_t> levels_in_both_arms(const Stages& s) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t l = 0; l < s.levels.level_count(); ++l) {
    bool inside = true, left = false, right = false;
    for (std::uint32_t c = s.levels.offsets[l]; c < s.levels.offsets[l + 1]; ++c) {
      const Vec3 p = crossing_position(s.cloud, s.levels.crossings[c]);
      inside = inside && p.z > 0.5 && p.z < 9.5;
      left = left || p.x < 0.0;
      right = right || p.x > 0.0;
    }
    if (inside && left && right) out.push_back(l);
  }
  return out;
}

TEST(SplitSections, TwoArmsInOneLevelGiveTwoSections) {
  const Stages& s = test::u_tubes();
  ASSERT_EQ(s.components.count(), 1u);
  const std::vector<std::uint32_t> both = levels_in_both_arms(s);
  ASSERT_GE(both.size(), 20u);
  for (SectionRule rule : {SectionRule::kBand, SectionRule::kRadius}) {
    const Sections sections = split(s, rule);
    expect_consistent(s, sections);
    for (std::uint32_t l : both) {
      ASSERT_EQ(sections.level_offsets[l + 1] - sections.level_offsets[l], 2u)
          << to_string(rule) << " level " << l;
      const Section& a = sections.sections[sections.level_offsets[l]];
      const Section& b = sections.sections[sections.level_offsets[l] + 1];
      // One section per arm, each centred near its arm's axis (x = +-5); a level of the
      // distance from the bend is a tilted, jagged ring, so the centroid strays up to ~0.35.
      EXPECT_LT(std::min(axis_distance(a.centroid, 5.0), axis_distance(b.centroid, 5.0)), 0.5);
      EXPECT_LT(std::min(axis_distance(a.centroid, -5.0), axis_distance(b.centroid, -5.0)), 0.5);
      EXPECT_GT(std::abs(a.centroid.x - b.centroid.x), 9.0);
    }
  }
}

TEST(SplitSections, TwoComponentsEachLevelOneTube) {
  const Stages& s = test::two_tubes();
  ASSERT_EQ(s.components.count(), 2u);
  for (SectionRule rule : {SectionRule::kBand, SectionRule::kRadius}) {
    const Sections sections = split(s, rule);
    expect_consistent(s, sections);
    std::size_t single = 0;
    for (std::uint32_t l = 0; l < s.levels.level_count(); ++l) {
      const double axis_x = s.levels.level_component[l] == 0 ? 0.0 : 10.0;
      for (std::uint32_t j = sections.level_offsets[l]; j < sections.level_offsets[l + 1]; ++j) {
        // Every section of a component's level lies on that component's tube.
        EXPECT_LT(axis_distance(sections.sections[j].centroid, axis_x), 1.2);
      }
      single += sections.level_offsets[l + 1] - sections.level_offsets[l] == 1 ? 1 : 0;
    }
    EXPECT_GE(static_cast<double>(single), 0.95 * static_cast<double>(s.levels.level_count()))
        << to_string(rule);
  }
}

TEST(SplitSections, CylinderBandRuleGivesOneRingPerLevel) {
  const Stages& s = test::closed_cylinder();
  ASSERT_EQ(s.components.count(), 1u);
  const Sections band = split(s, SectionRule::kBand);
  expect_consistent(s, band);
  const std::size_t levels = s.levels.level_count();
  ASSERT_GE(levels, 50u);
  std::size_t single = 0;
  std::size_t middle = 0;
  for (std::uint32_t l = 0; l < levels; ++l) {
    const std::uint32_t count = band.level_offsets[l + 1] - band.level_offsets[l];
    single += count == 1 ? 1 : 0;
    if (count != 1) continue;
    const Section& ring = band.sections[band.level_offsets[l]];
    if (ring.centroid.z < 2.5 || ring.centroid.z > 7.5) continue;
    ++middle;
    EXPECT_LT(axis_distance(ring.centroid, 0.0), 0.15) << "level " << l;
    EXPECT_NEAR(ring.radius, 1.0, 0.15) << "level " << l;
  }
  EXPECT_GE(static_cast<double>(single), 0.95 * static_cast<double>(levels));
  EXPECT_GE(middle, levels / 4);
}

TEST(SplitSections, CylinderPaperRuleShattersRings) {
  // Documents the trap of the paper's literal rule: crossings bunch beside graph vertices, so
  // the median second-neighbour distance measures a bunch and the 2-NN graph falls apart.
  const Stages& s = test::closed_cylinder();
  const Sections band = split(s, SectionRule::kBand);
  const Sections paper = split(s, SectionRule::kPaper);
  expect_consistent(s, paper);
  EXPECT_GT(paper.sections.size(), 10 * band.sections.size())
      << "paper " << paper.sections.size() << " band " << band.sections.size();
}

TEST(SplitSections, SharedVertexRuleIsConsistent) {
  const Stages& s = test::u_tubes();
  const Sections shared = split(s, SectionRule::kSharedVertex);
  expect_consistent(s, shared);
  // Never joins the two arms: every section lies in one arm.
  for (std::uint32_t l : levels_in_both_arms(s)) {
    ASSERT_GE(shared.level_offsets[l + 1] - shared.level_offsets[l], 2u);
    for (std::uint32_t j = shared.level_offsets[l]; j < shared.level_offsets[l + 1]; ++j) {
      EXPECT_GT(std::abs(shared.sections[j].centroid.x), 3.5);
    }
  }
}

TEST(SplitSections, SameResultForOneAndTwoThreads) {
  const Stages& s = test::u_tubes();
  const int saved = omp_get_max_threads();
  for (SectionRule rule : {SectionRule::kBand, SectionRule::kPaper, SectionRule::kRadius,
                           SectionRule::kSharedVertex}) {
    omp_set_num_threads(1);
    const Sections one = split(s, rule);
    omp_set_num_threads(2);
    const Sections two = split(s, rule);
    omp_set_num_threads(saved);
    EXPECT_EQ(one.level_offsets, two.level_offsets) << to_string(rule);
    EXPECT_EQ(one.crossing_section, two.crossing_section) << to_string(rule);
    ASSERT_EQ(one.sections.size(), two.sections.size());
    for (std::size_t j = 0; j < one.sections.size(); ++j) {
      EXPECT_EQ(one.sections[j].level, two.sections[j].level);
      EXPECT_EQ(one.sections[j].crossing_count, two.sections[j].crossing_count);
      EXPECT_EQ(one.sections[j].centroid, two.sections[j].centroid);
      EXPECT_EQ(one.sections[j].radius, two.sections[j].radius);
    }
  }
}

TEST(SplitSections, NoLevelsGiveNoSections) {
  const Stages& s = test::two_tubes();
  LevelSets empty;
  empty.component_first_level.assign(s.components.count() + 1, 0);
  empty.offsets.assign(1, 0);
  for (SectionRule rule : {SectionRule::kBand, SectionRule::kPaper, SectionRule::kRadius,
                           SectionRule::kSharedVertex}) {
    const Sections sections =
        split_sections(s.cloud, s.graph, s.components, s.field, empty, rule, 2.0);
    EXPECT_TRUE(sections.sections.empty());
    EXPECT_EQ(sections.level_offsets, (std::vector<std::uint32_t>{0}));
    EXPECT_TRUE(sections.crossing_section.empty());
  }
}

TEST(CrossingPosition, InterpolatesAlongTheEdge) {
  PointCloud cloud;
  cloud.points = {{0.0, 0.0, 0.0}, {2.0, -4.0, 8.0}};
  const Vec3 p = crossing_position(cloud, Crossing{0, 1, 0.25F, 1.0F});
  EXPECT_DOUBLE_EQ(p.x, 0.5);
  EXPECT_DOUBLE_EQ(p.y, -1.0);
  EXPECT_DOUBLE_EQ(p.z, 2.0);
  const Vec3 q = crossing_position(cloud, Crossing{1, 0, 1.0F, 1.0F});
  EXPECT_EQ(q, (Vec3{0.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace geoskel
