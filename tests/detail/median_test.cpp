#include "detail/median.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace geoskel::detail {
namespace {

std::vector<double> random_values(std::mt19937_64& rng, std::size_t count, int distinct) {
  std::uniform_int_distribution<int> pick(0, distinct - 1);
  std::vector<double> values(count);
  for (double& value : values) value = 0.25 * pick(rng);  // few distinct values: many ties
  return values;
}

TEST(SmallMedian, EqualsTheMedianOfNthElementForEveryCountUpTo40) {
  std::mt19937_64 rng(11);
  for (std::size_t count = 0; count <= 40; ++count) {
    for (int distinct : {2, 5, 1000}) {
      for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> values = random_values(rng, count, distinct);
        std::vector<double> copy = values;
        ASSERT_EQ(small_median_in_place(values), median_in_place(copy))
            << count << " values, " << distinct << " distinct";
      }
    }
  }
}

TEST(SmallMedian, InfiniteValuesCountAsTheLargest) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> values = {inf, inf, 1.0};
  EXPECT_EQ(small_median_in_place(values), inf);
  values = {inf, 2.0, 1.0, inf};
  EXPECT_EQ(small_median_in_place(values), 2.0);
}

}  // namespace
}  // namespace geoskel::detail
