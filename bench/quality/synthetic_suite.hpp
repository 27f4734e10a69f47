#pragma once

// The fixed, seeded synthetic suite: shape families times scan conditions.

#include <cstdint>
#include <string>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "support/centerline.hpp"

namespace geoskel::bench {

/// A shape family member with its known centerline.
struct SuiteShape {
  std::string name;
  test::Centerline truth;
};

/// One case: a shape sampled under one condition.
struct SyntheticCase {
  std::string shape;
  std::string condition;
  test::Centerline truth;
  PointCloud cloud;
  bool clean = false;  ///< uniform, noise-free sampling (the radius target applies)
};

/// cylinder, half torus, helix, Y, five-limb star, random trees of depth 3, 4, 5 (two tree
/// seeds each), U with arms 1.5 r apart, T, trunk with a thin twig. quick: three of them.
std::vector<SuiteShape> suite_shapes(bool quick);

/// clean, noise 2/5/10 %, density 10x, planar scan, holes, one-sided, 1 % outliers, 10k and
/// 200k points (the others have 20k). quick: four of them at 10k points.
std::vector<std::string> suite_conditions(bool quick);

/// The shape sampled under the condition, from a seed derived from the case's position in the
/// suite (so every case is reproducible alone).
SyntheticCase make_case(const SuiteShape& shape, const std::string& condition, bool quick,
                        std::uint64_t seed);

}  // namespace geoskel::bench
