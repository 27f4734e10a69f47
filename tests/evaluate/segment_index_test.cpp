// The nearest-segment index behind score_skeleton, against brute force.

#include "evaluate/segment_index.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "support/deterministic_random.hpp"

namespace geoskel::evaluate {
namespace {

using test::DeterministicRandom;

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

TEST(SegmentIndex, QueryFarFromEveryCellIsExactAndQuick) {
  // Two tiny clusters 400 cells apart: a query between them would scan ~10^7 empty cells
  // shell by shell; the index falls back to a scan over its few segments instead.
  std::vector<RadiusSegment> segments;
  for (int i = 0; i < 20; ++i) {
    const double x = static_cast<double>(i) * 0.01;
    segments.push_back({{x, 0, 0}, {x, 0.05, 0}, 1.0, 1.0});
    segments.push_back({{100 + x, 100, 100}, {100 + x, 100.05, 100}, 1.0, 1.0});
  }
  const SegmentIndex index(segments, 0.25);
  const NearestOnSegment nearest = index.nearest({60, 60, 60});
  ASSERT_NE(nearest.segment, BoxGrid::npos);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : segments) {
    best = std::min(best, distance(Vec3{60, 60, 60},
                                   lerp(s.a, s.b, closest_parameter(s.a, s.b, {60, 60, 60}))));
  }
  EXPECT_DOUBLE_EQ(nearest.distance, best);
}

TEST(SegmentIndex, EmptyIndexAnswersInfinity) {
  const SegmentIndex index({}, 1.0);
  EXPECT_EQ(index.nearest({0, 0, 0}).segment, BoxGrid::npos);
  EXPECT_EQ(index.nearest({0, 0, 0}).distance, std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace geoskel::evaluate
