#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "geoskel/sections.hpp"
#include "sections/level_partition.hpp"

namespace geoskel {
namespace {

std::vector<Crossing> with_lengths(const std::vector<float>& lengths) {
  std::vector<Crossing> c;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    c.push_back(Crossing{static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 100), 0.5F,
                         lengths[i]});
  }
  return c;
}

TEST(PartitionByEdgeRadius, BunchedRingStaysWhole) {
  // The ring that shatters under the paper's rule (bunches 0.52 apart) stays one piece when
  // the scale is the graph edge (0.3): 2 x 0.3 > 0.52.
  std::vector<Vec3> p;
  for (int b = 0; b < 12; ++b) {
    const double a = 2.0 * std::numbers::pi * b / 12.0;
    for (int k = 0; k < 3; ++k) p.push_back({std::cos(a) + 0.01 * k, std::sin(a), 0.0});
  }
  const std::vector<Crossing> c = with_lengths(std::vector<float>(p.size(), 0.3F));
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> label = detail::partition_by_edge_radius(p, c, 2.0, count);
  EXPECT_EQ(count, 1u);
  for (std::uint32_t l : label) EXPECT_EQ(l, 0u);
  // Edges of 0.1: 2 x 0.1 < 0.5, the bunches fall apart.
  const std::vector<Crossing> short_edges = with_lengths(std::vector<float>(p.size(), 0.1F));
  detail::partition_by_edge_radius(p, short_edges, 2.0, count);
  EXPECT_EQ(count, 12u);
}

TEST(PartitionByEdgeRadius, TwoRingsTwoPieces) {
  // Two unit rings 10 apart, 40 crossings each, interleaved; edge length 0.2 (ring spacing
  // 0.157).
  std::vector<Vec3> p;
  for (int i = 0; i < 40; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 40.0;
    p.push_back({10.0 + std::cos(a), std::sin(a), 3.0});
    p.push_back({std::cos(a), std::sin(a), 3.0});
  }
  const std::vector<Crossing> c = with_lengths(std::vector<float>(p.size(), 0.2F));
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> label = detail::partition_by_edge_radius(p, c, 2.0, count);
  EXPECT_EQ(count, 2u);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(label[i], i % 2) << i;
}

TEST(PartitionByEdgeRadius, EitherEndpointsRadiusJoins) {
  // 1.5 apart: the first crossing's radius (2 x 1.0) reaches the second, the second's
  // (2 x 0.1) does not; they are joined either way. A third point 3 away from both is alone.
  const std::vector<Vec3> p = {{0, 0, 0}, {1.5, 0, 0}, {0, 3.5, 0}};
  std::uint32_t count = 0;
  EXPECT_EQ(detail::partition_by_edge_radius(p, with_lengths({1.0F, 0.1F, 0.1F}), 2.0, count),
            (std::vector<std::uint32_t>{0, 0, 1}));
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(detail::partition_by_edge_radius(p, with_lengths({0.1F, 1.0F, 0.1F}), 2.0, count),
            (std::vector<std::uint32_t>{0, 0, 1}));
  EXPECT_EQ(count, 2u);
  EXPECT_EQ(detail::partition_by_edge_radius(p, with_lengths({0.1F, 0.1F, 0.1F}), 2.0, count),
            (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(count, 3u);
  // The cut factor scales the radius: 2 x 0.1 x 10 = 2 reaches 1.5 but not 3.5 or 3.8.
  EXPECT_EQ(detail::partition_by_edge_radius(p, with_lengths({0.1F, 0.1F, 0.1F}), 20.0, count),
            (std::vector<std::uint32_t>{0, 0, 1}));
  EXPECT_EQ(count, 2u);
}

TEST(PartitionByEdgeRadius, TinyLevels) {
  std::uint32_t count = 9;
  EXPECT_TRUE(detail::partition_by_edge_radius({}, {}, 2.0, count).empty());
  EXPECT_EQ(count, 0u);
  const std::vector<Vec3> one = {{1, 1, 1}};
  EXPECT_EQ(detail::partition_by_edge_radius(one, with_lengths({1.0F}), 2.0, count),
            (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(count, 1u);
}

}  // namespace
}  // namespace geoskel
