#include "sections/fit_arcs_along_chains.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sections/fit_section_circle.hpp"

namespace geoskel::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kArcSpan = 100.0 * kPi / 180.0;  // too short for fit_section_circle
constexpr std::size_t kArcPoints = 24;

/// Levels along a straight tube on the z axis, one section per level unless a test adds
/// more, each an arc of the ring seen from one side; the crossings sit on the points
/// themselves (lower = upper, t = 0), and the linked skeleton is one chain.
struct TubeScene {
  PointCloud cloud;
  LevelSets levels;
  Sections sections;
  Skeleton skeleton;

  /// Adds a section of `count` points on the ring of `radius` around (0, 0, z) from angle
  /// `first` over `span`, as split_sections leaves a section it did not trust: the centre at
  /// the barycenter, the radius the median distance to it.
  void add_section(std::uint32_t level, double z, double radius, double first, double span,
                   std::size_t count) {
    add_ring_section(level, {0, 0, z}, {1, 0, 0}, {0, 1, 0}, radius, first, span, count);
  }

  /// The same on the ring of `radius` around `centre` in the plane of the unit vectors u, v.
  void add_ring_section(std::uint32_t level, Vec3 centre, Vec3 u, Vec3 v, double radius,
                        double first, double span, std::size_t count) {
    Section section;
    section.level = level;
    section.crossing_count = static_cast<std::uint32_t>(count);
    std::vector<Vec3> points;
    for (std::size_t i = 0; i < count; ++i) {
      const double a = first + span * static_cast<double>(i) / static_cast<double>(count - 1);
      points.push_back(centre + u * (radius * std::cos(a)) + v * (radius * std::sin(a)));
    }
    for (const Vec3& p : points) {
      const auto index = static_cast<std::uint32_t>(cloud.points.size());
      cloud.points.push_back(p);
      levels.crossings.push_back(Crossing{index, index, 0.0F, 0.1F});
      sections.crossing_section.push_back(static_cast<std::uint32_t>(sections.sections.size()));
      section.centroid += p;
    }
    section.centroid = section.centroid / static_cast<double>(count);
    section.centre = section.centroid;
    std::vector<double> spread;
    for (const Vec3& p : points) spread.push_back(distance(p, section.centroid));
    std::nth_element(spread.begin(), spread.begin() + static_cast<std::ptrdiff_t>(count / 2),
                     spread.end());
    section.radius = spread[count / 2];
    sections.sections.push_back(section);
  }

  /// One arc of 200 degrees per level along a tube of radius 1 bent around the y axis, its axis
  /// a circle of radius `bend` in the x-z plane, levels 0.2 apart along it.
  static TubeScene bent_chain(std::uint32_t level_count, double bend) {
    TubeScene scene;
    for (std::uint32_t l = 0; l < level_count; ++l) {
      const Vec3 out = axis_direction_of_bend(l, bend);
      scene.add_ring_section(l, out * bend, out, {0, 1, 0}, 1.0, -0.3, 200.0 * kPi / 180.0,
                             kArcPoints);
    }
    scene.finish();
    return scene;
  }

  /// The outward direction, from the bend's centre, of level l's axis point on bent_chain.
  static Vec3 axis_direction_of_bend(std::uint32_t l, double bend) {
    const double angle = 0.2 * l / bend;
    return {std::cos(angle), 0.0, std::sin(angle)};
  }

  /// One arc section per level, radius radius_of(level), linked into a chain, and at level
  /// `split_level` also the rest of the ring split off (as by a hole), a section of its own.
  template <class RadiusOf>
  static TubeScene chain(std::uint32_t level_count, const RadiusOf& radius_of,
                         std::uint32_t split_level = ~0U) {
    TubeScene scene;
    for (std::uint32_t l = 0; l < level_count; ++l) {
      scene.add_section(l, 0.2 * l, radius_of(l), 0.3, kArcSpan, kArcPoints);
      if (l == split_level)
        scene.add_section(l, 0.2 * l, radius_of(l), 0.3 + kArcSpan + 0.5, 2.0, kArcPoints);
    }
    scene.finish();
    return scene;
  }

 private:
  void finish() {
    const std::uint32_t level_count = sections.sections.back().level + 1;
    sections.level_offsets.assign(level_count + 1, 0);
    for (const Section& s : sections.sections) ++sections.level_offsets[s.level + 1];
    for (std::uint32_t l = 0; l < level_count; ++l)
      sections.level_offsets[l + 1] += sections.level_offsets[l];
    levels.values.resize(level_count);
    std::int32_t last_of_chain = -1;
    for (std::size_t s = 0; s < sections.sections.size(); ++s) {
      SkeletonNode node;
      node.position = sections.sections[s].centre;
      node.radius = sections.sections[s].radius;
      const bool first_of_level = s == sections.level_offsets[sections.sections[s].level];
      node.parent = first_of_level ? last_of_chain : -1;
      if (first_of_level) last_of_chain = static_cast<std::int32_t>(s);
      skeleton.nodes.push_back(node);
    }
  }
};

TEST(FitArcsAlongChains, ShortArcsOfOneTubeMoveOntoItsAxis) {
  const TubeScene scene = TubeScene::chain(12, [](std::uint32_t) { return 1.0; });
  // Each section alone is refused: an arc of 100 degrees has a radius over 1.6 times its spread.
  const std::span<const Vec3> first(scene.cloud.points.data(), kArcPoints);
  const Section& section = scene.sections.sections[0];
  EXPECT_FALSE(fit_section_circle(first, section.centroid, section.radius).fitted);

  const std::vector<ArcCentre> arcs =
      fit_arcs_along_chains(scene.cloud, scene.levels, scene.sections, scene.skeleton);
  ASSERT_EQ(arcs.size(), 12u);
  for (std::size_t s = 0; s < arcs.size(); ++s) {
    ASSERT_TRUE(arcs[s].valid) << "section " << s;
    EXPECT_NEAR(arcs[s].centre.x, 0.0, 1e-9);
    EXPECT_NEAR(arcs[s].centre.y, 0.0, 1e-9);
    EXPECT_NEAR(arcs[s].centre.z, 0.2 * static_cast<double>(s), 1e-9);
    EXPECT_NEAR(arcs[s].radius, 1.0, 1e-9);
    EXPECT_EQ(arcs[s].from, scene.skeleton.nodes[s].position);
  }
}

TEST(FitArcsAlongChains, OnABentTubeTheAxisPointComesFromTheSectionsOwnRing) {
  // A tube bent to 4 radii, seen from one side: the straight cylinder through a section and
  // its neighbours sits off the bent axis (its centres were 0.010 r off); the section's own ring
  // across that cylinder's axis is on it, but for the chain's ends, whose axis direction comes
  // from the chain on one side only.
  constexpr double kBend = 4.0;
  const TubeScene scene = TubeScene::bent_chain(16, kBend);
  const std::vector<ArcCentre> arcs =
      fit_arcs_along_chains(scene.cloud, scene.levels, scene.sections, scene.skeleton);
  std::size_t valid = 0;
  for (std::size_t s = 0; s < arcs.size(); ++s) {
    if (!arcs[s].valid) continue;
    ++valid;
    const Vec3 axis_point =
        TubeScene::axis_direction_of_bend(static_cast<std::uint32_t>(s), kBend) * kBend;
    const bool end = s < 2 || s + 2 >= arcs.size();
    EXPECT_LT(distance(arcs[s].centre, axis_point), end ? 0.005 : 1e-6) << "section " << s;
  }
  EXPECT_GE(valid, 12u);
}

TEST(FitArcsAlongChains, FitsThatDisagreeAlongTheChainAreNotTrusted) {
  // Radii alternating 1 and 1.6 from level to level: no arc agrees with its neighbours, as
  // the scattered fits of a sparse scan.
  const TubeScene scene =
      TubeScene::chain(12, [](std::uint32_t l) { return l % 2 == 0 ? 1.0 : 1.6; });
  for (const ArcCentre& arc :
       fit_arcs_along_chains(scene.cloud, scene.levels, scene.sections, scene.skeleton)) {
    EXPECT_FALSE(arc.valid);
  }
}

TEST(FitArcsAlongChains, AnotherSectionOfTheLevelNearbyBlocksTheFitButNotTheAxis) {
  // Level 6 also has the rest of its ring, split off as by a hole: its own fit is not trusted,
  // but it lies between arcs that agree and takes its axis point from them. The split-off
  // piece is on no chain and keeps its barycenter.
  const TubeScene scene = TubeScene::chain(
      12, [](std::uint32_t) { return 1.0; }, 6);
  const std::vector<ArcCentre> arcs =
      fit_arcs_along_chains(scene.cloud, scene.levels, scene.sections, scene.skeleton);
  for (std::size_t s = 0; s < arcs.size(); ++s) {
    const std::uint32_t level = scene.sections.sections[s].level;
    const bool split_off = scene.skeleton.nodes[s].parent < 0 && s > 0;
    ASSERT_EQ(arcs[s].valid, !split_off) << "section " << s << " level " << level;
    if (split_off) continue;
    EXPECT_NEAR(arcs[s].centre.x, 0.0, 1e-9) << "section " << s;
    EXPECT_NEAR(arcs[s].centre.y, 0.0, 1e-9) << "section " << s;
    EXPECT_NEAR(arcs[s].centre.z, 0.2 * level, 1e-9) << "section " << s;
  }
}

TEST(FitArcsAlongChains, APieceOfARingJustPastASpurTakesTheAxisAroundIt) {
  // Level 5 splits into the tube's arc and a spur (the split-off section, now a child of level
  // 4): the arc's own fit is blocked by the spur's section beside it, and its chain upwards
  // ends at level 4, which has two children. It still lies between level 4's arc and level
  // 6's, and moves onto the axis; the spur does not.
  TubeScene scene = TubeScene::chain(
      12, [](std::uint32_t) { return 1.0; }, 5);
  const std::size_t arc = 5;
  const std::size_t spur = 6;
  ASSERT_EQ(scene.sections.sections[spur].level, 5u);
  ASSERT_EQ(scene.skeleton.nodes[spur].parent, -1);
  scene.skeleton.nodes[spur].parent = 4;
  const std::vector<ArcCentre> arcs =
      fit_arcs_along_chains(scene.cloud, scene.levels, scene.sections, scene.skeleton);
  ASSERT_TRUE(arcs[arc].valid);
  EXPECT_NEAR(arcs[arc].centre.x, 0.0, 1e-9);
  EXPECT_NEAR(arcs[arc].centre.y, 0.0, 1e-9);
  EXPECT_NEAR(arcs[arc].centre.z, 1.0, 1e-9);
  EXPECT_NEAR(arcs[arc].radius, 1.0, 1e-9);
  EXPECT_FALSE(arcs[spur].valid);
}

TEST(FitArcsAlongChains, TooShortAChainIsNotTrusted) {
  const TubeScene scene = TubeScene::chain(2, [](std::uint32_t) { return 1.0; });
  for (const ArcCentre& arc :
       fit_arcs_along_chains(scene.cloud, scene.levels, scene.sections, scene.skeleton)) {
    EXPECT_FALSE(arc.valid);
  }
}

TEST(MoveNodesToArcCentres, OnlyNodesStillWhereTheyWereLinkedMove) {
  Skeleton skeleton;
  skeleton.nodes.resize(3);
  skeleton.nodes[0].position = {1, 0, 0};
  skeleton.nodes[1].position = {1, 0, 1};
  skeleton.nodes[2].position = {5, 5, 5};  // moved by the refine stage
  std::vector<ArcCentre> arcs(5);
  arcs[0] = {true, {1, 0, 0}, {0, 0, 0}, 2.0};  // alone on node 0, unchanged: moves
  arcs[1] = {true, {1, 0, 1}, {0, 0, 1}, 2.0};  // node 1 also holds linked node 2: moves
  arcs[2] = {false, {}, {}, 0.0};
  arcs[3] = {true, {1, 0, 2}, {0, 0, 2}, 2.0};  // node 2 is no longer where it was linked
  arcs[4] = {true, {1, 0, 3}, {0, 0, 3}, 2.0};  // removed
  const std::vector<std::int32_t> remap = {0, 1, 1, 2, -1};
  const std::vector<bool> moved = move_nodes_to_arc_centres(arcs, remap, skeleton);
  EXPECT_EQ(moved, (std::vector<bool>{true, true, false}));
  EXPECT_EQ(skeleton.nodes[0].position, (Vec3{0, 0, 0}));
  EXPECT_EQ(skeleton.nodes[0].radius, 2.0);
  EXPECT_EQ(skeleton.nodes[1].position, (Vec3{0, 0, 1}));
  EXPECT_EQ(skeleton.nodes[2].position, (Vec3{5, 5, 5}));
}

}  // namespace
}  // namespace geoskel::detail
