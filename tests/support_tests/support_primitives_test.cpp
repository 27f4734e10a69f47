#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/deterministic_random.hpp"
#include "support/segment_index.hpp"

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

TEST(SegmentIndex, MatchesBruteForce) {
  DeterministicRandom random(11);
  std::vector<RadiusSegment> segments;
  for (int i = 0; i < 500; ++i) {
    const Vec3 a{random.uniform(-10, 10), random.uniform(-10, 10), random.uniform(-10, 10)};
    const double length = i % 50 == 0 ? 15.0 : random.uniform(0.0, 1.0);  // a few long ones
    const Vec3 b = a + Vec3{random.normal(), random.normal(), random.normal()} * length;
    segments.push_back({a, b, 1.0, 2.0});
  }
  segments.push_back({{3, 3, 3}, {3, 3, 3}, 0.5, 0.5});  // a point segment
  const SegmentIndex index(segments, 0.7);
  for (int q = 0; q < 2000; ++q) {
    const double spread = q % 20 == 0 ? 100.0 : 12.0;  // some queries far outside the grid
    const Vec3 p{random.uniform(-spread, spread), random.uniform(-spread, spread),
                 random.uniform(-spread, spread)};
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : segments) {
      best = std::min(best, distance(p, lerp(s.a, s.b, closest_parameter(s.a, s.b, p))));
    }
    const NearestOnSegment nearest = index.nearest(p);
    ASSERT_NE(nearest.segment, BoxGrid::npos);
    ASSERT_DOUBLE_EQ(nearest.distance, best) << q;
    const auto& s = segments[nearest.segment];
    EXPECT_NEAR(nearest.radius, s.radius_a + (s.radius_b - s.radius_a) * nearest.t, 1e-12);
  }
}

TEST(SegmentIndex, EmptyIndexAnswersInfinity) {
  const SegmentIndex index({}, 1.0);
  EXPECT_EQ(index.nearest({0, 0, 0}).segment, BoxGrid::npos);
  EXPECT_EQ(index.nearest({0, 0, 0}).distance, std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace geoskel::test
