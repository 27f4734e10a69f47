#include "detail/grouped_indices.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstdint>
#include <random>
#include <vector>

namespace geoskel::detail {
namespace {

/// The grouping by one vector per row, in index order: what GroupedIndices must equal.
std::vector<std::vector<std::uint32_t>> rows_one_by_one(const std::vector<std::int32_t>& keys,
                                                        std::size_t key_count) {
  std::vector<std::vector<std::uint32_t>> rows(key_count);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] >= 0 && static_cast<std::size_t>(keys[i]) < key_count)
      rows[static_cast<std::size_t>(keys[i])].push_back(static_cast<std::uint32_t>(i));
  }
  return rows;
}

void expect_rows(const GroupedIndices& grouped,
                 const std::vector<std::vector<std::uint32_t>>& expected) {
  ASSERT_EQ(grouped.row_count(), expected.size());
  for (std::size_t r = 0; r < expected.size(); ++r) {
    const std::span<const std::uint32_t> row = grouped.of(r);
    ASSERT_EQ(std::vector<std::uint32_t>(row.begin(), row.end()), expected[r]) << "row " << r;
  }
}

TEST(GroupedIndices, RowsHoldTheirIndicesInOrderAndSkipKeysOutOfRange) {
  const std::vector<std::int32_t> keys = {2, -1, 0, 2, 5, 1, 0, 3, 2};
  const GroupedIndices grouped(keys, 4);  // key 5 is out of range, -1 too
  expect_rows(grouped, rows_one_by_one(keys, 4));
  EXPECT_EQ(grouped.items.size(), 7u);
}

// Large enough to be grouped in one chunk per thread: the rows must be those of one pass, at
// any thread count.
TEST(GroupedIndices, ManyIndicesGroupTheSameWhateverTheThreads) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::int32_t> pick(-3, 999);  // some left out
  std::vector<std::int32_t> keys(400000);
  for (std::int32_t& key : keys) key = pick(rng);
  const std::vector<std::vector<std::uint32_t>> expected = rows_one_by_one(keys, 1000);
  const int threads = omp_get_max_threads();
  for (int t : {1, 2, 3, 4}) {
    omp_set_num_threads(t);
    const GroupedIndices grouped(keys, 1000);
    expect_rows(grouped, expected);
  }
  omp_set_num_threads(threads);
}

}  // namespace
}  // namespace geoskel::detail
