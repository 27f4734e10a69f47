#include <gtest/gtest.h>

#include <cstdint>

#include "link/tree_edge_crossings.hpp"
#include "sections/stage_fixtures.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

/// Every (level, tree edge) pair answers what the binary search answers, crossing or not;
/// with a fine level spacing many tree edges cross two or more levels, and only the first
/// comes from the index.
void expect_same_as_search(const test::Stages& s) {
  const detail::TreeEdgeCrossings index(s.levels, s.field);
  std::size_t found = 0;
  for (std::uint32_t w = 0; w < s.field.predecessor.size(); ++w) {
    const std::uint32_t p = s.field.predecessor[w];
    if (p == kNoVertex) continue;
    const std::uint32_t component = s.components.label[w];
    for (std::uint32_t level = s.levels.component_first_level[component];
         level < s.levels.component_first_level[component + 1]; ++level) {
      const std::uint32_t expected = s.levels.find_crossing(level, p, w);
      ASSERT_EQ(index.find(level, p, w), expected)
          << "level " << level << " edge " << p << "-" << w;
      found += expected != kNoVertex ? 1 : 0;
    }
  }
  EXPECT_GT(found, s.field.predecessor.size() / 4);
}

TEST(TreeEdgeCrossings, AnswersAsTheSearchOnATree) {
  test::SampleOptions options;
  options.point_count = 3000;
  expect_same_as_search(test::run_stages(test::sample_tube_surface(test::random_tree({}), options),
                                         test::lowest_z()));
}

TEST(TreeEdgeCrossings, AnswersAsTheSearchWhereEdgesCrossSeveralLevels) {
  test::SampleOptions options;
  options.point_count = 2000;
  LevelSpacing fine;
  fine.level_count = 600;
  expect_same_as_search(test::run_stages(
      test::sample_tube_surface(test::cylinder(8.0, 1.0), options), test::lowest_z(), fine));
}

}  // namespace
}  // namespace geoskel
