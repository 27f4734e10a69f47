#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "geoskel/error.hpp"
#include "geoskel/geodesic_field.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "geoskel/params.hpp"
#include "geoskel/source.hpp"

namespace geoskel {
namespace {

/// A path graph over the given points: i -- i + 1 for consecutive points of one run, runs
/// separated by a break (no edge between run_end - 1 and run_end).
NeighborhoodGraph chain_graph(const PointCloud& cloud, const std::vector<std::size_t>& breaks) {
  const std::size_t n = cloud.size();
  auto linked = [&](std::size_t a) {  // is a -- a + 1 an edge?
    if (a + 1 >= n) return false;
    for (std::size_t b : breaks) {
      if (a + 1 == b) return false;
    }
    return true;
  };
  NeighborhoodGraph g;
  g.neighbor_count = 1;
  g.offsets.push_back(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && linked(i - 1)) {
      g.targets.push_back(static_cast<std::uint32_t>(i - 1));
      g.lengths.push_back(static_cast<float>(distance(cloud.points[i], cloud.points[i - 1])));
    }
    if (linked(i)) {
      g.targets.push_back(static_cast<std::uint32_t>(i + 1));
      g.lengths.push_back(static_cast<float>(distance(cloud.points[i], cloud.points[i + 1])));
    }
    g.offsets.push_back(static_cast<std::uint32_t>(g.targets.size()));
  }
  return g;
}

/// Ten points on the x axis, then ten on a parallel line far away, each line its own
/// component. The second line runs backwards in x and wiggles in y and z.
PointCloud two_lines() {
  PointCloud cloud;
  for (int i = 0; i < 10; ++i) cloud.points.push_back({static_cast<double>(i), 0.0, 0.0});
  for (int i = 0; i < 10; ++i) {
    cloud.points.push_back({100.0 - static_cast<double>(i), 50.0 + (i % 2 == 0 ? 0.1 : -0.1),
                            static_cast<double>((i * 7) % 10)});
  }
  return cloud;
}

TEST(ChooseSources, AutoOnALineIsTheLastPoint) {
  PointCloud cloud;
  for (int i = 0; i < 25; ++i) cloud.points.push_back({0.5 * i, 0.0, 0.0});
  const NeighborhoodGraph g = chain_graph(cloud, {});
  const GraphComponents components = find_connected_components(g);
  ASSERT_EQ(components.count(), 1u);
  EXPECT_EQ(choose_sources(cloud, g, components, SourceSpec{}), (std::vector<std::uint32_t>{24}));
}

TEST(ChooseSources, AutoIsFarthestFromFirstPointPerComponent) {
  // The first point of the line sits in the middle: the farthest end is the longer side.
  PointCloud cloud;
  cloud.points.push_back({3.0, 0.0, 0.0});
  for (int i = 0; i < 3; ++i) cloud.points.push_back({2.0 - i, 0.0, 0.0});  // 1..3: x = 2, 1, 0
  NeighborhoodGraph g;
  // Vertex 0 (x = 3) joined to 1 (x = 2) and to 4.. (x = 4, 5, 6, 7, 8).
  for (int i = 0; i < 5; ++i) cloud.points.push_back({4.0 + i, 0.0, 0.0});  // 4..8
  // Edges: 3-2, 2-1, 1-0, 0-4, 4-5, 5-6, 6-7, 7-8.
  const std::vector<std::vector<std::uint32_t>> rows = {{1, 4}, {0, 2}, {1, 3}, {2}, {0, 5},
                                                        {4, 6}, {5, 7}, {6, 8}, {7}};
  g.offsets.push_back(0);
  for (std::size_t v = 0; v < rows.size(); ++v) {
    for (std::uint32_t t : rows[v]) {
      g.targets.push_back(t);
      g.lengths.push_back(static_cast<float>(distance(cloud.points[v], cloud.points[t])));
    }
    g.offsets.push_back(static_cast<std::uint32_t>(g.targets.size()));
  }
  const GraphComponents components = find_connected_components(g);
  EXPECT_EQ(choose_sources(cloud, g, components, SourceSpec{}), (std::vector<std::uint32_t>{8}));

  // Two components: each gets the far end from its own first vertex.
  const PointCloud lines = two_lines();
  const NeighborhoodGraph lg = chain_graph(lines, {10});
  const GraphComponents lc = find_connected_components(lg);
  ASSERT_EQ(lc.count(), 2u);
  EXPECT_EQ(choose_sources(lines, lg, lc, SourceSpec{}), (std::vector<std::uint32_t>{9, 19}));
}

TEST(ChooseSources, IndexFixesItsComponentOthersStayAuto) {
  const PointCloud cloud = two_lines();
  const NeighborhoodGraph g = chain_graph(cloud, {10});
  const GraphComponents components = find_connected_components(g);
  SourceSpec spec;
  spec.kind = SourceSpec::Kind::kIndex;
  spec.index = 13;
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{9, 13}));
  spec.index = 4;
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{4, 19}));
}

TEST(ChooseSources, IndexOutOfRangeThrows) {
  const PointCloud cloud = two_lines();
  const NeighborhoodGraph g = chain_graph(cloud, {10});
  const GraphComponents components = find_connected_components(g);
  SourceSpec spec;
  spec.kind = SourceSpec::Kind::kIndex;
  spec.index = 20;
  EXPECT_THROW(choose_sources(cloud, g, components, spec), Error);
  try {
    choose_sources(cloud, g, components, spec);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadParams);
  }
  spec.index = 19;
  EXPECT_NO_THROW(choose_sources(cloud, g, components, spec));
}

TEST(ChooseSources, ExtremePerComponent) {
  const PointCloud cloud = two_lines();
  const NeighborhoodGraph g = chain_graph(cloud, {10});
  const GraphComponents components = find_connected_components(g);
  SourceSpec spec;
  spec.kind = SourceSpec::Kind::kExtreme;
  // Lowest z: line 1 is all z = 0 (ties go to the first, 0); line 2 has z = (7 i) % 10,
  // zero at i = 0 (vertex 10).
  spec.axis = 2;
  spec.highest = false;
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{0, 10}));
  // Highest z: line 2 has z = 9 at i = 7 (7 * 7 = 49): vertex 17.
  spec.highest = true;
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{0, 17}));
  // Highest x: line 1's last point, line 2's first point (x = 100).
  spec.axis = 0;
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{9, 10}));
  // Lowest x.
  spec.highest = false;
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{0, 19}));
  // Highest y: line 2 has y = 50.1 at even i, first at vertex 10.
  spec.axis = 1;
  spec.highest = true;
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{0, 10}));
  // Lowest y: 49.9 at odd i, first at vertex 11.
  spec.highest = false;
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{0, 11}));
}

TEST(ChooseSources, CoordinatePicksTheNearestPoint) {
  const PointCloud cloud = two_lines();
  const NeighborhoodGraph g = chain_graph(cloud, {10});
  const GraphComponents components = find_connected_components(g);
  SourceSpec spec;
  spec.kind = SourceSpec::Kind::kCoordinate;
  spec.coordinate = {3.4, 1.0, -1.0};  // nearest: (3, 0, 0)
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{3, 19}));
  spec.coordinate = {95.2, 49.0, 5.0};  // x = 95 is i = 5 (vertex 15), z = 5
  EXPECT_EQ(choose_sources(cloud, g, components, spec), (std::vector<std::uint32_t>{9, 15}));
}

TEST(ParseSource, RoundTrips) {
  for (const std::string text : {"auto", "12", "lowest-z", "highest-y", "lowest-x", "highest-x"}) {
    EXPECT_EQ(to_string(parse_source(text)), text);
  }
  const SourceSpec automatic = parse_source("auto");
  EXPECT_EQ(automatic.kind, SourceSpec::Kind::kAuto);
  const SourceSpec index = parse_source("12");
  EXPECT_EQ(index.kind, SourceSpec::Kind::kIndex);
  EXPECT_EQ(index.index, 12u);
  const SourceSpec low = parse_source("lowest-z");
  EXPECT_EQ(low.kind, SourceSpec::Kind::kExtreme);
  EXPECT_EQ(low.axis, 2);
  EXPECT_FALSE(low.highest);
  const SourceSpec high = parse_source("highest-y");
  EXPECT_EQ(high.kind, SourceSpec::Kind::kExtreme);
  EXPECT_EQ(high.axis, 1);
  EXPECT_TRUE(high.highest);
  const SourceSpec point = parse_source("1.5,-2,3");
  EXPECT_EQ(point.kind, SourceSpec::Kind::kCoordinate);
  EXPECT_EQ(point.coordinate, (Vec3{1.5, -2.0, 3.0}));
  // The coordinate's string parses back to the same coordinate.
  const SourceSpec again = parse_source(to_string(point));
  EXPECT_EQ(again.kind, SourceSpec::Kind::kCoordinate);
  EXPECT_EQ(again.coordinate, point.coordinate);
  const SourceSpec awkward = parse_source(to_string(parse_source("0.1,1e-7,-123456.789")));
  EXPECT_EQ(awkward.coordinate, (Vec3{0.1, 1e-7, -123456.789}));
}

TEST(ParseSource, LargestIndex) {
  // 2^32 - 1 is kNoVertex, the largest valid index one less.
  const SourceSpec spec = parse_source("4294967294");
  EXPECT_EQ(spec.kind, SourceSpec::Kind::kIndex);
  EXPECT_EQ(spec.index, 4294967294u);
}

TEST(ParseSource, InvalidStringsThrow) {
  for (const std::string text : {"lowest-w", "1,2", "abc", "-1", "", "1,2,3,4", "12x", "highest-",
                                 "nan,1,2", "1,inf,2", "1,,2", "+12", "4294967295"}) {
    EXPECT_THROW(parse_source(text), Error) << '"' << text << '"';
  }
  try {
    parse_source("lowest-w");
    ADD_FAILURE() << "no throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadParams);
  }
}

}  // namespace
}  // namespace geoskel
