#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/deterministic_random.hpp"

namespace geoskel::test {
namespace {

TEST(DeterministicRandom, UniformIsTheTop53BitsOfMt19937_64) {
  // The standard fixes the 10000th output of a default-seeded mt19937_64.
  DeterministicRandom random(5489u);
  for (int i = 0; i < 9999; ++i) random.uniform();
  EXPECT_EQ(random.uniform(),
            static_cast<double>(9981545732273789042ULL >> 11) / 9007199254740992.0);
}

TEST(DeterministicRandom, NormalHasUnitSigma) {
  DeterministicRandom random(3);
  const int n = 100000;
  double sum = 0.0;
  double sum_squares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = random.normal();
    sum += x;
    sum_squares += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_squares / n), 1.0, 4.0 / std::sqrt(2.0 * n));
}

TEST(DeterministicRandom, IndexStaysInRange) {
  DeterministicRandom random(9);
  for (int i = 0; i < 10000; ++i) EXPECT_LT(random.index(3), 3u);
}

}  // namespace
}  // namespace geoskel::test
