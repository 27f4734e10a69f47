#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "sections/level_partition.hpp"

namespace geoskel {
namespace {

TEST(PartitionBySharedVertex, JoinsCrossingsSharingAnEndpoint) {
  // Sorted by (lower, upper) as a level set is. (0,5) and (0,6) share 0; (1,6) shares 6 with
  // (0,6); (2,7) alone... until (4,7) shares 7; (3,8) alone.
  const std::vector<Crossing> c = {{0, 5, 0.5F, 1.0F}, {0, 6, 0.5F, 1.0F}, {1, 6, 0.5F, 1.0F},
                                   {2, 7, 0.5F, 1.0F}, {3, 8, 0.5F, 1.0F}, {4, 7, 0.5F, 1.0F}};
  std::uint32_t count = 0;
  EXPECT_EQ(detail::partition_by_shared_vertex(c, count),
            (std::vector<std::uint32_t>{0, 0, 0, 1, 2, 1}));
  EXPECT_EQ(count, 3u);
}

TEST(PartitionBySharedVertex, ChainThroughAlternatingEndpoints) {
  // (0,10) -(10)- (1,10) -(1)- (1,11) -(11)- (2,11) ... one strip of a ring: one piece.
  std::vector<Crossing> c;
  for (std::uint32_t i = 0; i < 8; ++i) {
    c.push_back({i, 100 + i, 0.5F, 1.0F});
    c.push_back({i + 1, 100 + i, 0.5F, 1.0F});
  }
  std::sort(c.begin(), c.end(), [](const Crossing& a, const Crossing& b) {
    return a.lower < b.lower || (a.lower == b.lower && a.upper < b.upper);
  });
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> label = detail::partition_by_shared_vertex(c, count);
  EXPECT_EQ(count, 1u);
  for (std::uint32_t l : label) EXPECT_EQ(l, 0u);
}

TEST(PartitionBySharedVertex, DisjointEdgesAreSeparate) {
  const std::vector<Crossing> c = {{0, 5, 0.5F, 1.0F}, {1, 6, 0.5F, 1.0F}, {2, 7, 0.5F, 1.0F}};
  std::uint32_t count = 0;
  EXPECT_EQ(detail::partition_by_shared_vertex(c, count), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(count, 3u);
  EXPECT_TRUE(detail::partition_by_shared_vertex({}, count).empty());
  EXPECT_EQ(count, 0u);
}

}  // namespace
}  // namespace geoskel
