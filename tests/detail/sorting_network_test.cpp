#include "detail/sorting_network.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace geoskel::detail {
namespace {

TEST(SortingNetwork, SortsEveryOrderOfEightValues) {
  std::vector<double> order = {0, 1, 2, 3, 4, 5, 6, 7};
  do {
    double v[8];
    std::copy(order.begin(), order.end(), v);
    sort_by_network<8>(v);
    ASSERT_TRUE(std::is_sorted(v, v + 8));
  } while (std::next_permutation(order.begin(), order.end()));
}

std::vector<double> random_values(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, 19);
  std::vector<double> values(32);
  for (double& value : values) value = pick(rng);  // 20 distinct values: ties too
  return values;
}

TEST(SortingNetwork, SortsSixteenAndThirtyTwoValues) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<double> values = random_values(rng);
    std::vector<double> expected = values;
    std::sort(expected.begin(), expected.end());
    sort_by_network<16>(values.data());
    EXPECT_TRUE(std::is_sorted(values.begin(), values.begin() + 16));
    sort_by_network<32>(values.data());
    EXPECT_EQ(values, expected);  // sorted, and the same values
  }
}

}  // namespace
}  // namespace geoskel::detail
