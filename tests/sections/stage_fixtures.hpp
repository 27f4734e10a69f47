#pragma once

// The real stages up to the level sets, run on a few synthetic tubes, shared by the tests of
// sections and links. Each shape is built once per test run (they take a while in Debug).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "geoskel/geodesic_field.hpp"
#include "geoskel/level_sets.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/params.hpp"
#include "geoskel/point_cloud.hpp"
#include "geoskel/source.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel::test {

struct Stages {
  PointCloud cloud;
  NeighborhoodGraph graph;
  GraphComponents components;
  std::vector<std::uint32_t> sources;
  GeodesicField field;
  LevelSets levels;
};

inline Stages run_stages(PointCloud cloud, const SourceSpec& source,
                         const LevelSpacing& spacing = {}) {
  Stages s;
  s.cloud = std::move(cloud);
  s.graph = build_neighborhood_graph(s.cloud, 10, 10, 24);
  s.components = find_connected_components(s.graph);
  s.sources = choose_sources(s.cloud, s.graph, s.components, source);
  s.field = compute_geodesic_field(s.graph, s.sources);
  s.levels = extract_level_sets(s.graph, s.field, s.components, spacing);
  return s;
}

inline SourceSpec lowest_z() {
  SourceSpec spec;
  spec.kind = SourceSpec::Kind::kExtreme;
  spec.axis = 2;
  spec.highest = false;
  return spec;
}

/// Points uniform by area on an open cylinder of radius 1 along z, z in [0, length], with its
/// axis through (x, 0).
inline void append_open_cylinder(PointCloud& cloud, double x, double length, std::size_t count,
                                 std::mt19937_64& rng) {
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (std::size_t i = 0; i < count; ++i) {
    const double angle = 2.0 * std::numbers::pi * u();
    cloud.points.push_back({x + std::cos(angle), std::sin(angle), length * u()});
  }
}

/// Two parallel open tubes of radius 1 and length 10, axes at x = 0 and x = 10, 1500 points
/// each: two components.
inline const Stages& two_tubes() {
  static const Stages stages = [] {
    std::mt19937_64 rng(42);
    PointCloud cloud;
    append_open_cylinder(cloud, 0.0, 10.0, 1500, rng);
    append_open_cylinder(cloud, 10.0, 10.0, 1500, rng);
    return run_stages(std::move(cloud), SourceSpec{});
  }();
  return stages;
}

/// A U: two arms along +z at x = +-5 (radius 1, length 10, open ends) joined below z = 0 by a
/// half circle; the source at its lowest point, so levels above the bend cross both arms.
inline const Stages& u_tubes() {
  static const Stages stages = [] {
    SampleOptions options;
    options.point_count = 8000;
    options.seed = 3;
    options.cap_tips = false;
    return run_stages(sample_tube_surface(u_shape(8.0, 1.0, 10.0), options), lowest_z());
  }();
  return stages;
}

/// A closed cylinder of radius 1 along z, z in [0, 10] plus hemispherical caps, 20,000 points,
/// the source at the bottom of the lower cap.
inline const Stages& closed_cylinder() {
  static const Stages stages = [] {
    SampleOptions options;
    options.point_count = 20000;
    options.seed = 5;
    options.cap_tips = true;
    return run_stages(sample_tube_surface(cylinder(10.0, 1.0), options), lowest_z());
  }();
  return stages;
}

/// A Y: a stem along +z from the origin (length 8), two arms of length 8 at +-45 degrees in the
/// xz plane from the junction (0, 0, 8); radius 1, closed, 15,000 points; source at the stem's
/// tip (lowest z).
inline const Stages& y_tubes() {
  static const Stages stages = [] {
    SampleOptions options;
    options.point_count = 15000;
    options.seed = 7;
    options.cap_tips = true;
    return run_stages(
        sample_tube_surface(y_junction(8.0, 8.0, std::numbers::pi / 4.0, 1.0), options),
        lowest_z());
  }();
  return stages;
}

}  // namespace geoskel::test
