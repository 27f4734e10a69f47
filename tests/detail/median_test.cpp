#include "detail/median.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace
}  // namespace geoskel::detail
