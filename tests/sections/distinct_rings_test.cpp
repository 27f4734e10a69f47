#include "sections/distinct_rings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace geoskel::detail {
namespace {

/// Points on the circle of `radius` about `centre` in the xy plane, from angle `from` to `to`.
std::vector<Vec3> arc(Vec3 centre, double radius, double from, double to, int count = 48) {
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    const double a = from + (to - from) * i / (count - 1);
    points.push_back(centre + Vec3{radius * std::cos(a), radius * std::sin(a), 0.0});
  }
  return points;
}

RingPiece piece(std::vector<Vec3> points) {
  RingPiece p;
  p.points = std::move(points);
  p.circle = circle_through(p.points);
  return p;
}

constexpr double kTurn = 2.0 * std::numbers::pi;

TEST(DistinctRings, AWholeRingIsWholeAndAHalfRingIsNot) {
  const std::vector<Vec3> ring = arc({1, 2, 3}, 0.5, 0.0, kTurn * 47 / 48);
  EXPECT_TRUE(is_whole_ring(ring, circle_through(ring)));
  const std::vector<Vec3> half = arc({1, 2, 3}, 0.5, 0.0, kTurn / 2);
  EXPECT_FALSE(is_whole_ring(half, circle_through(half)));
}

TEST(DistinctRings, TwoTubesRingsLieApart) {
  const RingPiece a = piece(arc({0, 0, 0}, 1.0, 0.0, kTurn * 47 / 48));
  const RingPiece b = piece(arc({2.3, 0, 0}, 0.8, 0.0, kTurn * 47 / 48));
  EXPECT_TRUE(rings_apart(a, b));
}

TEST(DistinctRings, TwoArcsOfOneRingDoNot) {
  const RingPiece a = piece(arc({0, 0, 0}, 1.0, 0.0, 0.55 * kTurn));
  const RingPiece b = piece(arc({0, 0, 0}, 1.0, 0.6 * kTurn, 0.95 * kTurn));
  EXPECT_FALSE(rings_apart(a, b));
}

}  // namespace
}  // namespace geoskel::detail
