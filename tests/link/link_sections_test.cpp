#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geoskel/link_sections.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "geoskel/sections.hpp"
#include "geoskel/skeleton.hpp"
#include "sections/stage_fixtures.hpp"

namespace geoskel {
namespace {

using test::Stages;

Sections band_sections(const Stages& s) {
  return split_sections(s.cloud, s.graph, s.components, s.field, s.levels, SectionRule::kBand, 2.0);
}

/// Parents at the previous level of the same component; first-level sections roots or hung
/// from the largest section of their level; node data copied from the sections.
void expect_linked_by_levels(const Stages& s, const Sections& sections, const Skeleton& skeleton) {
  ASSERT_EQ(skeleton.size(), sections.sections.size());
  for (std::size_t j = 0; j < skeleton.size(); ++j) {
    const SkeletonNode& node = skeleton.nodes[j];
    const Section& section = sections.sections[j];
    const std::uint32_t component = s.levels.level_component[section.level];
    const std::uint32_t first_level = s.levels.component_first_level[component];
    EXPECT_EQ(node.position, section.centre);
    EXPECT_EQ(node.radius, section.radius);
    EXPECT_EQ(node.component, component);
    EXPECT_EQ(node.level, static_cast<std::int32_t>(section.level - first_level));
    if (section.level == first_level) {
      // The largest first-level section (first on ties) is the root; others hang from it.
      std::uint32_t largest = sections.level_offsets[section.level];
      for (std::uint32_t k = largest; k < sections.level_offsets[section.level + 1]; ++k) {
        if (sections.sections[k].crossing_count > sections.sections[largest].crossing_count) {
          largest = k;
        }
      }
      EXPECT_EQ(node.parent, j == largest ? -1 : static_cast<std::int32_t>(largest)) << j;
      continue;
    }
    ASSERT_GE(node.parent, 0) << "section " << j << " at level " << section.level;
    const Section& parent = sections.sections[static_cast<std::size_t>(node.parent)];
    EXPECT_EQ(parent.level + 1, section.level) << j;
    EXPECT_EQ(s.levels.level_component[parent.level], component) << j;
  }
}

TEST(LinkSections, PathGivesAChainThroughTheCrossings) {
  // Points on the x axis, spacing 0.5, path graph: each level is one crossing, one section.
  PointCloud cloud;
  NeighborhoodGraph graph;
  graph.neighbor_count = 1;
  graph.offsets.push_back(0);
  for (std::uint32_t i = 0; i < 21; ++i) {
    cloud.points.push_back({0.5 * i, 0.0, 0.0});
    if (i > 0) {
      graph.targets.push_back(i - 1);
      graph.lengths.push_back(0.5F);
    }
    if (i < 20) {
      graph.targets.push_back(i + 1);
      graph.lengths.push_back(0.5F);
    }
    graph.offsets.push_back(static_cast<std::uint32_t>(graph.targets.size()));
  }
  const GraphComponents components = find_connected_components(graph);
  const GeodesicField field = compute_geodesic_field(graph, {0});
  const LevelSets levels = extract_level_sets(graph, field, components, {7, 0.13, 0.91});
  for (SectionRule rule : {SectionRule::kBand, SectionRule::kSharedVertex}) {
    const Sections sections = split_sections(cloud, graph, components, field, levels, rule, 2.0);
    ASSERT_EQ(sections.sections.size(), 7u);
    const Skeleton skeleton = link_sections(levels, sections, field);
    ASSERT_EQ(skeleton.size(), 7u);
    for (std::int32_t j = 0; j < 7; ++j) {
      const SkeletonNode& node = skeleton.nodes[static_cast<std::size_t>(j)];
      EXPECT_EQ(node.parent, j - 1);
      EXPECT_EQ(node.level, j);
      EXPECT_NEAR(node.position.x, levels.values[static_cast<std::size_t>(j)], 1e-5);
      EXPECT_EQ(node.radius, 0.0);
    }
    EXPECT_EQ(count_branch_nodes(skeleton), 0u);
    EXPECT_EQ(count_endpoints(skeleton), 2u);
  }
}

TEST(LinkSections, YParentsAreOneLevelDown) {
  const Stages& s = test::y_tubes();
  ASSERT_EQ(s.components.count(), 1u);
  const Sections sections = band_sections(s);
  const Skeleton skeleton = link_sections(s.levels, sections, s.field);
  expect_linked_by_levels(s, sections, skeleton);
  EXPECT_GE(count_roots(skeleton), 1u);
}

TEST(LinkSections, YHasOneBranchNodeWithAChildOnEachArm) {
  const Stages& s = test::y_tubes();
  const Sections sections = band_sections(s);
  const Skeleton raw = link_sections(s.levels, sections, s.field);
  // Before any refinement: exactly one node has children on both arms (x > 0.5 and x < -0.5),
  // just above the junction at (0, 0, 8): the level sets split where the arms' inner walls
  // part (the crotch, at z = 8 + sqrt(2)), so the fork lands between z = 8 and 10.5.
  std::vector<std::vector<std::size_t>> children(raw.size());
  for (std::size_t j = 0; j < raw.size(); ++j) {
    if (raw.nodes[j].parent >= 0)
      children[static_cast<std::size_t>(raw.nodes[j].parent)].push_back(j);
  }
  std::size_t forks = 0;
  for (std::size_t j = 0; j < raw.size(); ++j) {
    bool left = false, right = false;
    for (std::size_t c : children[j]) {
      left = left || raw.nodes[c].position.x < -0.5;
      right = right || raw.nodes[c].position.x > 0.5;
    }
    if (!(left && right)) continue;
    ++forks;
    EXPECT_NEAR(raw.nodes[j].position.z, 9.25, 1.25);
    EXPECT_LT(std::abs(raw.nodes[j].position.x), 1.0);
  }
  EXPECT_EQ(forks, 1u);

  Skeleton pruned = raw;
  prune_spurs(pruned, 2.0);
  EXPECT_EQ(count_branch_nodes(pruned), 1u);
  EXPECT_EQ(count_endpoints(pruned), 3u);
  EXPECT_EQ(count_roots(pruned), 1u);
  // The branch node's two children lie on different arms.
  const std::vector<std::uint32_t> counts = child_counts(pruned);
  for (std::size_t j = 0; j < pruned.size(); ++j) {
    if (counts[j] < 2) continue;
    EXPECT_EQ(counts[j], 2u);
    EXPECT_NEAR(pruned.nodes[j].position.z, 9.25, 1.25);
    std::vector<double> child_x;
    for (const SkeletonNode& n : pruned.nodes) {
      if (n.parent == static_cast<std::int32_t>(j)) child_x.push_back(n.position.x);
    }
    ASSERT_EQ(child_x.size(), 2u);
    EXPECT_LT(child_x[0] * child_x[1], 0.0);
  }
  // The tips: one at the end of each arm, in its cap: the arm's axis ends at
  // (+-8 sin 45, 0, 8 + 8 cos 45) = (+-5.66, 0, 13.66), the cap reaches 1 further.
  for (std::size_t j = 0; j < pruned.size(); ++j) {
    if (counts[j] != 0) continue;
    EXPECT_NEAR(std::abs(pruned.nodes[j].position.x), 6.0, 0.7) << j;
    EXPECT_NEAR(pruned.nodes[j].position.z, 14.0, 0.7) << j;
  }
  // The root is the stem's bottom section.
  for (const SkeletonNode& n : pruned.nodes) {
    if (n.parent < 0) {
      EXPECT_LT(n.position.z, 0.5);
      EXPECT_LT(std::hypot(n.position.x, n.position.y), 0.3);
    }
  }
}

TEST(LinkSections, CylinderIsOneChain) {
  const Stages& s = test::closed_cylinder();
  const Sections sections = band_sections(s);
  Skeleton skeleton = link_sections(s.levels, sections, s.field);
  expect_linked_by_levels(s, sections, skeleton);
  prune_spurs(skeleton, 2.0);
  EXPECT_EQ(count_branch_nodes(skeleton), 0u);
  EXPECT_EQ(count_endpoints(skeleton), 2u);
  EXPECT_EQ(count_roots(skeleton), 1u);
}

TEST(SectionBelow, WalksDownToTheLevelBelow) {
  const Stages& s = test::closed_cylinder();
  const Sections sections = band_sections(s);
  const LevelSets& levels = s.levels;
  ASSERT_GE(levels.level_count(), 10u);
  const double step = levels.values[1] - levels.values[0];
  std::size_t checked = 0;
  for (std::uint32_t v = 0; v < s.cloud.size() && checked < 40; v += 97) {
    const Vec3 p = s.cloud.points[v];
    if (p.z < 6.0 || p.z > 8.0) continue;
    ++checked;
    const double d = s.field.distance[v];
    // The last level at or below d.
    const auto above = std::upper_bound(levels.values.begin(), levels.values.end(), d);
    ASSERT_NE(above, levels.values.begin());
    const auto level = static_cast<std::uint32_t>(above - levels.values.begin() - 1);
    const std::uint32_t section = section_below(v, level, levels, sections, s.field);
    ASSERT_NE(section, kNoVertex) << v;
    EXPECT_EQ(sections.sections[section].level, level);
    // The ring just below the vertex: its height within one level step (plus the jaggedness
    // of the cut) under the vertex.
    const double z = sections.sections[section].centroid.z;
    EXPECT_LE(z, p.z + 0.3) << v;
    EXPECT_GE(z, p.z - step - 0.3) << v;
    // A level further down: the ring at roughly the height where the distance drops by the
    // difference of the two levels.
    const std::uint32_t lower_level = level / 2;
    const std::uint32_t far = section_below(v, lower_level, levels, sections, s.field);
    ASSERT_NE(far, kNoVertex);
    EXPECT_EQ(sections.sections[far].level, lower_level);
    const double drop = d - levels.values[lower_level];
    EXPECT_NEAR(sections.sections[far].centroid.z, p.z - drop, 0.4) << v;
    // A level above the vertex is never met walking down.
    if (level + 1 < levels.level_count()) {
      EXPECT_EQ(section_below(v, level + 1, levels, sections, s.field), kNoVertex);
    }
  }
  EXPECT_GE(checked, 20u);
}

TEST(SectionBelow, SourceIsBelowEveryLevel) {
  const Stages& s = test::closed_cylinder();
  const Sections sections = band_sections(s);
  for (std::uint32_t l = 0; l < s.levels.level_count(); l += 7) {
    EXPECT_EQ(section_below(s.sources[0], l, s.levels, sections, s.field), kNoVertex);
  }
}

}  // namespace
}  // namespace geoskel
