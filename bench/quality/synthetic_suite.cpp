#include "synthetic_suite.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "support/synthetic_shapes.hpp"

namespace geoskel::bench {
namespace {

constexpr double kPi = std::numbers::pi;

test::Centerline tree(int depth, std::uint64_t seed) {
  test::RandomTreeOptions options;
  options.depth = depth;
  options.seed = seed;
  return test::random_tree(options);
}

/// Unit vector along the longest extent of the centerline's bounding box: the scanner's slice
/// and gradient direction (cross-sections of the main tube wherever the shape has one).
Vec3 longest_axis(const test::Centerline& truth) {
  Vec3 lo = truth.nodes.front().position;
  Vec3 hi = lo;
  for (const auto& node : truth.nodes) {
    const Vec3 p = node.position;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 extent = hi - lo;
  if (extent.x >= extent.y && extent.x >= extent.z) return {1, 0, 0};
  return extent.y >= extent.z ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
}

/// About one hole per 4 radii of centerline, at least 3: patches everywhere, tubes intact.
std::size_t hole_count_for(const test::Centerline& truth) {
  double length_in_radii = 0.0;
  for (const auto& node : truth.nodes) {
    if (node.parent < 0) continue;
    const auto& parent = truth.nodes[static_cast<std::size_t>(node.parent)];
    length_in_radii += distance(node.position, parent.position) / node.radius;
  }
  return std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(length_in_radii / 4.0)));
}

test::SampleOptions options_for(const test::Centerline& truth, const std::string& condition,
                                bool quick, std::uint64_t seed) {
  test::SampleOptions o;
  o.point_count = quick ? 10000 : 20000;
  o.seed = seed;
  if (condition == "noise 2%")
    o.noise = 0.02;
  else if (condition == "noise 5%")
    o.noise = 0.05;
  else if (condition == "noise 10%")
    o.noise = 0.10;
  else if (condition == "density 10x") {
    o.density_ratio = 10.0;
    o.density_axis = longest_axis(truth);
  } else if (condition == "planar scan") {
    o.slice_axis = longest_axis(truth);
    o.slice_spacing = test::planar_scan_spacing(truth, o, 10.0);
  } else if (condition == "holes") {
    o.hole_count = hole_count_for(truth);
    o.hole_radius = 0.6;
  } else if (condition == "one-sided") {
    o.view_direction = Vec3{1.0, 0.3, 0.2} / norm(Vec3{1.0, 0.3, 0.2});
  } else if (condition == "outliers 1%")
    o.outlier_fraction = 0.01;
  else if (condition == "10k points")
    o.point_count = 10000;
  else if (condition == "200k points")
    o.point_count = 200000;
  else if (condition != "clean")
    throw std::invalid_argument("unknown condition " + condition);
  return o;
}

}  // namespace

std::vector<SuiteShape> suite_shapes(bool quick) {
  if (quick) {
    return {{"cylinder", test::cylinder(10.0, 1.0)},
            {"Y", test::y_junction(6.0, 6.0, 35.0 * kPi / 180.0, 1.0)},
            {"tree d4 s1", tree(4, 1)}};
  }
  std::vector<SuiteShape> shapes{
      {"cylinder", test::cylinder(10.0, 1.0)},
      {"half torus", test::half_torus(4.0, 1.0)},
      {"helix", test::helix(3.0, 4.0, 2.0, 0.6)},
      {"Y", test::y_junction(6.0, 6.0, 35.0 * kPi / 180.0, 1.0)},
      {"star 5", test::star(5, 6.0, 1.0)},
  };
  for (const int depth : {3, 4, 5}) {
    for (const std::uint64_t seed : {1u, 2u}) {
      shapes.push_back(
          {"tree d" + std::to_string(depth) + " s" + std::to_string(seed), tree(depth, seed)});
    }
  }
  shapes.push_back({"U gap 1.5r", test::u_shape(1.5, 1.0, 8.0)});
  shapes.push_back({"T", test::t_junction(12.0, 6.0, 1.0)});
  shapes.push_back({"trunk+twig", test::trunk_with_twig(10.0, 1.0, 6.0, 0.25)});
  return shapes;
}

std::vector<std::string> suite_conditions(bool quick) {
  if (quick) return {"clean", "noise 5%", "planar scan", "holes"};
  return {"clean", "noise 2%",  "noise 5%",    "noise 10%",  "density 10x", "planar scan",
          "holes", "one-sided", "outliers 1%", "10k points", "200k points"};
}

SyntheticCase make_case(const SuiteShape& shape, const std::string& condition, bool quick,
                        std::uint64_t seed) {
  SyntheticCase c;
  c.shape = shape.name;
  c.condition = condition;
  c.truth = shape.truth;
  c.cloud =
      test::sample_tube_surface(shape.truth, options_for(shape.truth, condition, quick, seed));
  c.clean = condition == "clean" || condition == "10k points" || condition == "200k points";
  return c;
}

}  // namespace geoskel::bench
