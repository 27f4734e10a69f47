#include "support/synthetic_shapes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "evaluate/segment_index.hpp"
#include "support/deterministic_random.hpp"
#include "support/tube_union.hpp"

namespace geoskel::test {
namespace {

constexpr double pi = std::numbers::pi;

/// Distance to the polyline tree over the local radius there, by brute force over every edge
/// (independent of the grids under test).
double brute_relative_distance(const Centerline& c, Vec3 p) {
  double best = std::numeric_limits<double>::infinity();
  double best_ratio = best;
  for (const auto& node : c.nodes) {
    if (node.parent < 0) continue;
    const auto& parent = c.nodes[static_cast<std::size_t>(node.parent)];
    const double t = evaluate::closest_parameter(parent.position, node.position, p);
    const double d = distance(p, lerp(parent.position, node.position, t));
    if (d < best) {
      best = d;
      best_ratio = d / (parent.radius + (node.radius - parent.radius) * t);
    }
  }
  return best_ratio;
}

/// min over edges of (distance to the edge / radius at the nearest point of that edge): 1 on
/// the surface of a union of capsules, by brute force.
double brute_smallest_ratio(const Centerline& c, Vec3 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& node : c.nodes) {
    if (node.parent < 0) continue;
    const auto& parent = c.nodes[static_cast<std::size_t>(node.parent)];
    const double t = evaluate::closest_parameter(parent.position, node.position, p);
    const double d = distance(p, lerp(parent.position, node.position, t));
    best = std::min(best, d / (parent.radius + (node.radius - parent.radius) * t));
  }
  return best;
}

SampleOptions with_points(std::size_t count, std::uint64_t seed = 7) {
  SampleOptions options;
  options.point_count = count;
  options.seed = seed;
  return options;
}

struct NamedTruth {
  const char* name;
  Centerline truth;
  std::size_t branch_nodes;
  std::size_t endpoints;
};

std::vector<NamedTruth> constant_radius_truths() {
  return {{"cylinder", cylinder(10.0, 1.0), 0, 2},
          {"half_torus", half_torus(4.0, 1.0), 0, 2},
          {"helix", helix(3.0, 4.0, 2.0, 0.6), 0, 2},
          {"y_junction", y_junction(6.0, 6.0, 35.0 * pi / 180.0, 1.0), 1, 3},
          {"t_junction", t_junction(12.0, 6.0, 1.0), 1, 3},
          {"star", star(5, 6.0, 1.0), 1, 5},
          {"u_shape", u_shape(1.0, 1.0, 8.0), 0, 2}};
}

TEST(SyntheticShapes, BuildersCountBranchNodesAndEndpoints) {
  for (const auto& [name, truth, branches, ends] : constant_radius_truths()) {
    EXPECT_EQ(truth_branch_node_count(truth), branches) << name;
    EXPECT_EQ(truth_endpoint_count(truth), ends) << name;
  }
}

TEST(SyntheticShapes, RootWithTwoChildrenIsNotABranchNode) {
  Centerline c;
  c.nodes = {{{0, 0, 0}, 1.0, -1}, {{1, 0, 0}, 1.0, 0}, {{-1, 0, 0}, 1.0, 0}};
  EXPECT_EQ(truth_branch_node_count(c), 0u);
  EXPECT_EQ(truth_endpoint_count(c), 2u);
}

TEST(SyntheticShapes, BuildersSampleDenselyWithParentsFirst) {
  auto truths = constant_radius_truths();
  truths.push_back({"random_tree", random_tree({}), 0, 0});
  for (const auto& [name, truth, branches, ends] : truths) {
    ASSERT_FALSE(truth.nodes.empty()) << name;
    EXPECT_EQ(truth.nodes[0].parent, -1) << name;
    for (std::size_t i = 1; i < truth.nodes.size(); ++i) {
      const auto& node = truth.nodes[i];
      ASSERT_GE(node.parent, 0) << name << " vertex " << i;
      ASSERT_LT(static_cast<std::size_t>(node.parent), i) << name;
      const auto& parent = truth.nodes[static_cast<std::size_t>(node.parent)];
      EXPECT_LE(distance(node.position, parent.position),
                0.1 * std::min(node.radius, parent.radius))
          << name << " vertex " << i;
    }
  }
}

TEST(SyntheticShapes, PointCountIsExact) {
  for (const auto& [name, truth, branches, ends] : constant_radius_truths()) {
    EXPECT_EQ(sample_tube_surface(truth, with_points(1234)).size(), 1234u) << name;
  }
  SampleOptions options = with_points(1001);
  options.outlier_fraction = 0.25;
  options.noise = 0.1;
  options.cap_tips = false;
  EXPECT_EQ(sample_tube_surface(random_tree({}), options).size(), 1001u);
  EXPECT_TRUE(sample_tube_surface(cylinder(1, 1), with_points(0)).empty());
}

TEST(SyntheticShapes, PointsLieOnTheSurfaceOfConstantRadiusTubes) {
  for (const bool caps : {true, false}) {
    for (const auto& [name, truth, branches, ends] : constant_radius_truths()) {
      SampleOptions options = with_points(3000);
      options.cap_tips = caps;
      for (const Vec3 p : sample_tube_surface(truth, options).points) {
        ASSERT_NEAR(brute_relative_distance(truth, p), 1.0, 1e-6) << name << " caps " << caps;
      }
    }
  }
}

TEST(SyntheticShapes, PointsLieOnTheSurfaceOfTheTaperedTree) {
  const Centerline tree = random_tree({});
  const TubeUnion solid(tree, true);
  for (const Vec3 p : sample_tube_surface(tree, with_points(5000)).points) {
    ASSERT_NEAR(solid.relative_clearance(p), 0.0, 1e-6);  // on the surface, none inside
    // Against capsules (balls at every vertex) only the taper's second-order effect shows:
    // a vertex's ball pokes out of a cone by 1 - 1 / sqrt(1 + slope^2).
    const double ratio = brute_smallest_ratio(tree, p);
    ASSERT_LE(ratio, 1.0 + 1e-9);
    ASSERT_GE(ratio, 1.0 - 2e-3);
  }
}

TEST(SyntheticShapes, SameSeedGivesTheSameBytes) {
  SampleOptions options = with_points(2000, 42);
  options.noise = 0.05;
  options.outlier_fraction = 0.1;
  const Centerline tree = random_tree({});
  const auto a = sample_tube_surface(tree, options);
  const auto b = sample_tube_surface(random_tree({}), options);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(Vec3)), 0);
  options.seed = 43;
  const auto c = sample_tube_surface(tree, options);
  EXPECT_NE(std::memcmp(a.points.data(), c.points.data(), a.size() * sizeof(Vec3)), 0);
}

TEST(SyntheticShapes, RandomTreeDependsOnlyOnItsSeed) {
  RandomTreeOptions options;
  const Centerline a = random_tree(options);
  const Centerline b = random_tree(options);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    ASSERT_EQ(a.nodes[i].position, b.nodes[i].position);
    ASSERT_EQ(a.nodes[i].radius, b.nodes[i].radius);
  }
  options.seed = 2;
  const Centerline c = random_tree(options);
  EXPECT_TRUE(c.nodes.size() != a.nodes.size() ||
              c.nodes.back().position != a.nodes.back().position);
}

TEST(SyntheticShapes, NoiseHasTheRequestedSigmaAlongTheNormal) {
  SampleOptions options = with_points(20000);
  options.noise = 0.05;
  options.cap_tips = false;
  const double radius = 2.0;
  const auto cloud = sample_tube_surface(cylinder(20.0, radius), options);
  double sum = 0.0;
  double sum_squares = 0.0;
  for (const Vec3 p : cloud.points) {
    const double offset = std::hypot(p.x, p.y) / radius - 1.0;
    sum += offset;
    sum_squares += offset * offset;
  }
  const double n = static_cast<double>(cloud.size());
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_squares / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sigma, 0.05, 0.05 * 4.0 / std::sqrt(2.0 * n));
}

TEST(SyntheticShapes, OutliersHaveTheRequestedShare) {
  SampleOptions options = with_points(5000);
  options.outlier_fraction = 0.1;
  const Centerline truth = cylinder(10.0, 1.0);
  const auto cloud = sample_tube_surface(truth, options);
  const auto off_surface = std::count_if(cloud.points.begin(), cloud.points.end(), [&](Vec3 p) {
    return std::abs(brute_relative_distance(truth, p) - 1.0) > 1e-6;
  });
  EXPECT_EQ(off_surface, 500);
  // Shuffled in, not appended: some outlier among the first half.
  const auto first_half_off = std::count_if(
      cloud.points.begin(), cloud.points.begin() + 2500,
      [&](Vec3 p) { return std::abs(brute_relative_distance(truth, p) - 1.0) > 1e-6; });
  EXPECT_GT(first_half_off, 150);
}

/// Expected share, and the share seen with its binomial tolerance (4 sigma).
void expect_share(double seen, double expected, std::size_t n, const char* what) {
  const double sigma = std::sqrt(expected * (1.0 - expected) / static_cast<double>(n));
  EXPECT_NEAR(seen, expected, 4.0 * sigma) << what;
}

TEST(SyntheticShapes, CapsGetTheirShareOfTheArea) {
  const std::size_t n = 40000;
  const auto cloud = sample_tube_surface(cylinder(10.0, 1.0), with_points(n));
  const auto on_caps = std::count_if(cloud.points.begin(), cloud.points.end(),
                                     [](Vec3 p) { return p.z < 0.0 || p.z > 10.0; });
  // Two hemispheres 4 pi r^2 against the side 2 pi r L: 1/6.
  expect_share(static_cast<double>(on_caps) / static_cast<double>(n), 1.0 / 6.0, n, "caps");
}

TEST(SyntheticShapes, BentTubeIsUniformByAreaOnBothSides) {
  // On a torus the area element is (R + r cos phi): the outer half holds 1/2 + r/(pi R).
  const std::size_t n = 40000;
  SampleOptions options = with_points(n);
  options.cap_tips = false;
  const double major = 4.0;
  const auto cloud = sample_tube_surface(half_torus(major, 1.0), options);
  const auto outer = std::count_if(cloud.points.begin(), cloud.points.end(),
                                   [&](Vec3 p) { return std::hypot(p.x, p.y) > major; });
  expect_share(static_cast<double>(outer) / static_cast<double>(n), 0.5 + 1.0 / (pi * major), n,
               "outer half");
}

TEST(SyntheticShapes, TaperedTubeIsUniformByArea) {
  // r from 1 to 2 over z in [0, 10]: density in z proportional to r, so z < 5 holds
  // (5 + 1.25) / 15.
  Centerline cone;
  const int steps = 200;
  for (int i = 0; i <= steps; ++i) {
    const double u = static_cast<double>(i) / steps;
    cone.nodes.push_back({{0, 0, 10.0 * u}, 1.0 + u, i - 1});
  }
  const std::size_t n = 40000;
  SampleOptions options = with_points(n);
  options.cap_tips = false;
  const auto cloud = sample_tube_surface(cone, options);
  const auto low =
      std::count_if(cloud.points.begin(), cloud.points.end(), [](Vec3 p) { return p.z < 5.0; });
  expect_share(static_cast<double>(low) / static_cast<double>(n), 6.25 / 15.0, n, "lower half");
}

/// Length along the tree between two vertices, from arc lengths to the root.
double tree_path_length(const Centerline& c, const std::vector<double>& arc,
                        const std::vector<int>& depth, int a, int b) {
  const double total = arc[static_cast<std::size_t>(a)] + arc[static_cast<std::size_t>(b)];
  while (depth[static_cast<std::size_t>(a)] > depth[static_cast<std::size_t>(b)])
    a = c.nodes[static_cast<std::size_t>(a)].parent;
  while (depth[static_cast<std::size_t>(b)] > depth[static_cast<std::size_t>(a)])
    b = c.nodes[static_cast<std::size_t>(b)].parent;
  while (a != b) {
    a = c.nodes[static_cast<std::size_t>(a)].parent;
    b = c.nodes[static_cast<std::size_t>(b)].parent;
  }
  return total - 2.0 * arc[static_cast<std::size_t>(a)];
}

TEST(SyntheticShapes, RandomTreeBranchesAreTubularAndApart) {
  for (const int depth : {3, 4, 5}) {
    RandomTreeOptions options;
    options.depth = depth;
    options.seed = static_cast<std::uint64_t>(depth);
    const Centerline tree = random_tree(options);
    EXPECT_GE(truth_branch_node_count(tree), 1u) << depth;

    double smallest = tree.nodes[0].radius;
    double largest = tree.nodes[0].radius;
    for (const auto& node : tree.nodes) {
      smallest = std::min(smallest, node.radius);
      largest = std::max(largest, node.radius);
    }
    EXPECT_NEAR(largest / smallest, 4.0, 0.5) << depth;

    const auto degrees = centerline_degrees(tree);
    std::vector<double> arc(tree.nodes.size(), 0.0);
    std::vector<int> level(tree.nodes.size(), 0);
    for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
      const auto p = static_cast<std::size_t>(tree.nodes[i].parent);
      arc[i] = arc[p] + distance(tree.nodes[i].position, tree.nodes[p].position);
      level[i] = level[p] + 1;
    }
    // Branch length (junction or root to the next junction or tip) >= 4 x its radius.
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
      if (degrees[i] == 2) continue;
      int v = static_cast<int>(i);
      while (tree.nodes[static_cast<std::size_t>(v)].parent >= 0) {
        v = tree.nodes[static_cast<std::size_t>(v)].parent;
        if (degrees[static_cast<std::size_t>(v)] != 2) break;
      }
      if (v == static_cast<int>(i)) continue;
      EXPECT_GE(arc[i] - arc[static_cast<std::size_t>(v)],
                4.0 * tree.nodes[static_cast<std::size_t>(v)].radius)
          << depth << " branch ending at " << i;
    }
    // Tubes only touch near where they meet along the tree.
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        const auto& a = tree.nodes[i];
        const auto& b = tree.nodes[j];
        if (distance(a.position, b.position) >= a.radius + b.radius) continue;
        ASSERT_LE(tree_path_length(tree, arc, level, static_cast<int>(i), static_cast<int>(j)),
                  8.0 * std::max(a.radius, b.radius))
            << depth << ": vertices " << i << " and " << j;
      }
    }
  }
}

TEST(SyntheticShapes, RandomTreeJunctionAnglesAreAtLeast25Degrees) {
  const Centerline tree = random_tree({});
  const auto degrees = centerline_degrees(tree);
  std::vector<std::vector<std::size_t>> neighbors(tree.nodes.size());
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    neighbors[i].push_back(static_cast<std::size_t>(tree.nodes[i].parent));
    neighbors[static_cast<std::size_t>(tree.nodes[i].parent)].push_back(i);
  }
  for (std::size_t v = 0; v < tree.nodes.size(); ++v) {
    if (degrees[v] < 3) continue;
    const auto& n = neighbors[v];
    for (std::size_t a = 0; a < n.size(); ++a) {
      for (std::size_t b = 0; b < a; ++b) {
        const Vec3 u = tree.nodes[n[a]].position - tree.nodes[v].position;
        const Vec3 w = tree.nodes[n[b]].position - tree.nodes[v].position;
        const double angle = std::acos(dot(u, w) / (norm(u) * norm(w))) * 180.0 / pi;
        EXPECT_GE(angle, 25.0) << "junction " << v;
      }
    }
  }
}

TEST(SyntheticShapes, StandardShapesAreNamedAndSampled) {
  const auto shapes = standard_shapes(500, 3);
  std::vector<std::string> names;
  for (const auto& shape : shapes) {
    names.push_back(shape.name);
    EXPECT_EQ(shape.cloud.size(), 500u) << shape.name;
  }
  const std::vector<std::string> expected{"cylinder",   "half_torus", "helix",   "y_junction",
                                          "t_junction", "star",       "u_shape", "random_tree"};
  EXPECT_EQ(names, expected);
}

TEST(SyntheticShapes, RejectsBadInput) {
  Centerline bad;
  bad.nodes = {{{0, 0, 0}, 1.0, -1}, {{1, 0, 0}, 0.0, 0}};
  EXPECT_THROW(sample_tube_surface(bad, with_points(10)), std::invalid_argument);
  SampleOptions options = with_points(10);
  options.outlier_fraction = 1.5;
  EXPECT_THROW(sample_tube_surface(cylinder(1, 1), options), std::invalid_argument);
  EXPECT_THROW(cylinder(-1.0, 1.0), std::invalid_argument);
  RandomTreeOptions tree;
  tree.depth = 0;
  EXPECT_THROW(random_tree(tree), std::invalid_argument);
}

TEST(SyntheticShapes, TwoHundredThousandPointsTakeLittleTime) {
  const Centerline tree = random_tree({});
  const auto start = std::chrono::steady_clock::now();
  const auto cloud = sample_tube_surface(tree, with_points(200000));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(cloud.size(), 200000u);
  RecordProperty("seconds", std::to_string(seconds));
  std::printf("200k points on random_tree (%zu vertices): %.3f s\n", tree.nodes.size(), seconds);
  EXPECT_LT(seconds, 30.0);  // only a guard: Debug and sanitizer builds run here too
}

}  // namespace
}  // namespace geoskel::test
