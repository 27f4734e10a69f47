#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "sections/level_partition.hpp"
#include "stage_fixtures.hpp"

namespace geoskel {
namespace {

std::vector<Vec3> two_rows() {
  // Ten points spaced 0.1 along x from 0, and ten from x = 5: second-neighbour distance 0.1
  // for the 16 inner points, 0.2 for the 4 row ends, so the median is 0.1.
  std::vector<Vec3> p;
  for (int i = 0; i < 10; ++i) p.push_back({0.1 * i, 0.0, 0.0});
  for (int i = 0; i < 10; ++i) p.push_back({5.0 + 0.1 * i, 0.0, 0.0});
  return p;
}

TEST(PartitionByPaperRule, SeparatedRowsGiveTwoPieces) {
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> label = detail::partition_by_paper_rule(two_rows(), 2.0, count);
  EXPECT_EQ(count, 2u);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(label[i], i < 10 ? 0u : 1u) << i;
}

TEST(PartitionByPaperRule, LabelsInOrderOfFirstMember) {
  // Interleave the rows: labels follow the first point of each piece.
  const std::vector<Vec3> rows = two_rows();
  std::vector<Vec3> p;
  for (int i = 0; i < 10; ++i) {
    p.push_back(rows[static_cast<std::size_t>(10 + i)]);
    p.push_back(rows[static_cast<std::size_t>(i)]);
  }
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> label = detail::partition_by_paper_rule(p, 2.0, count);
  EXPECT_EQ(count, 2u);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(label[i], i % 2 == 0 ? 0u : 1u) << i;
}

TEST(PartitionByPaperRule, ThresholdIsCutFactorTimesMedianSecondDistance) {
  // w = cut * 0.1: below the spacing 0.1 every 2-NN edge is cut.
  std::uint32_t count = 0;
  detail::partition_by_paper_rule(two_rows(), 0.95, count);
  EXPECT_EQ(count, 20u);
  // Just above: neighbours at 0.1 joined, the rows stay apart.
  detail::partition_by_paper_rule(two_rows(), 1.05, count);
  EXPECT_EQ(count, 2u);
  // Huge: the 2-NN graph never links the rows (no point has a neighbour in the other row).
  detail::partition_by_paper_rule(two_rows(), 1000.0, count);
  EXPECT_EQ(count, 2u);
}

TEST(PartitionByPaperRule, BunchedRingShatters) {
  // A ring of 12 bunches of three crossings 0.01 apart, bunches ~0.52 apart: the median
  // second-neighbour distance is 0.02, so the ring falls into its bunches.
  std::vector<Vec3> p;
  for (int b = 0; b < 12; ++b) {
    const double a = 2.0 * std::numbers::pi * b / 12.0;
    for (int k = 0; k < 3; ++k) p.push_back({std::cos(a) + 0.01 * k, std::sin(a), 0.0});
  }
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> label = detail::partition_by_paper_rule(p, 2.0, count);
  EXPECT_EQ(count, 12u);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(label[i], i / 3);
}

TEST(PartitionByPaperRule, TinyLevels) {
  std::uint32_t count = 7;
  EXPECT_TRUE(detail::partition_by_paper_rule(std::vector<Vec3>{}, 2.0, count).empty());
  EXPECT_EQ(count, 0u);
  const std::vector<Vec3> one = {{1.0, 2.0, 3.0}};
  EXPECT_EQ(detail::partition_by_paper_rule(one, 2.0, count), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(count, 1u);
  // Two points: the second neighbour is the only one, so w = cut * their distance.
  const std::vector<Vec3> two = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  EXPECT_EQ(detail::partition_by_paper_rule(two, 2.0, count), (std::vector<std::uint32_t>{0, 0}));
  EXPECT_EQ(count, 1u);
  EXPECT_EQ(detail::partition_by_paper_rule(two, 0.5, count), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(count, 2u);
}

TEST(PartitionByPaperRule, DuplicatePositions) {
  // Three copies of one point and three of another far away.
  const std::vector<Vec3> p = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {9, 0, 0}, {9, 0, 0}, {9, 0, 0}};
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> label = detail::partition_by_paper_rule(p, 2.0, count);
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(label, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 1}));
}

}  // namespace
}  // namespace geoskel
