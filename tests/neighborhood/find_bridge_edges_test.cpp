// Bridges between the contours of a planar scan, and none on an ordinary surface sample.

#include <gtest/gtest.h>

#include <cmath>

#include "geoskel/extract_skeleton.hpp"
#include "geoskel/neighborhood_graph.hpp"
#include "neighborhood/bridge_edges.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"
#include "two_planar_tubes.hpp"

namespace geoskel {
namespace {

/// A shape sampled only on planes normal to z, ten times denser within them than across.
PointCloud planar_scan_of(const test::Centerline& truth, std::size_t points) {
  test::SampleOptions options;
  options.point_count = points;
  options.slice_spacing = test::planar_scan_spacing(truth, options, 10.0);
  return test::sample_tube_surface(truth, options);
}

std::size_t component_count(const NeighborhoodGraph& graph) {
  return find_connected_components(graph).count();
}

TEST(FindBridgeEdges, PointsOfOneContourLieAlongALineAndPatchPointsDoNot) {
  PointCloud cloud;
  for (int i = 0; i < 12; ++i) cloud.points.push_back({0.01 * i, 0.0002 * i * i, 0.0});
  std::vector<std::uint32_t> neighbors;
  for (std::uint32_t i = 1; i < 12; ++i) neighbors.push_back(i);
  EXPECT_TRUE(detail::neighbors_lie_along_a_line(cloud.points[0], cloud, neighbors.data(), 10));
  PointCloud patch;
  patch.points.push_back({0, 0, 0});
  for (int i = 0; i < 10; ++i) patch.points.push_back({std::cos(0.6 * i), std::sin(0.6 * i), 0.0});
  std::vector<std::uint32_t> around{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_FALSE(detail::neighbors_lie_along_a_line(patch.points[0], patch, around.data(), 10));
}

TEST(FindBridgeEdges, LinkTheContoursOfAPlanarScan) {
  const PointCloud cloud = planar_scan_of(test::cylinder(10.0, 1.0), 20000);
  const NeighborhoodGraph plain = build_neighborhood_graph(cloud, 10, 10, 10, 3.0, false);
  const NeighborhoodGraph bridged = build_neighborhood_graph(cloud, 10, 10, 10, 3.0, true);
  EXPECT_GT(component_count(plain), 10u);  // the contours, each on its own
  EXPECT_EQ(component_count(bridged), 1u);
  ASSERT_EQ(bridged.contour_gap.size(), cloud.size());
  // The contour gap is the spacing of the slices, several times the mean edge.
  const std::vector<float> spacing = vertex_spacing(bridged);
  std::size_t gapped = 0;
  for (std::size_t v = 0; v < cloud.size(); ++v) {
    if (bridged.contour_gap[v] > 0.0F) {
      ++gapped;
      EXPECT_GE(spacing[v], bridged.contour_gap[v]);
    }
  }
  EXPECT_GT(gapped, cloud.size() * 9 / 10);
}

/// Bridges with one end on each of two side-by-side tubes, told apart by x.
std::size_t bridges_between(const PointCloud& cloud, double split_x) {
  const std::vector<detail::Edge> bridges =
      detail::find_bridge_edges(cloud, detail::find_nearest_neighbors(cloud, 12), 10);
  std::size_t across = 0;
  for (const auto& [i, j] : bridges)
    across += (cloud.points[i].x < split_x) != (cloud.points[j].x < split_x) ? 1 : 0;
  return across;
}

TEST(FindBridgeEdges, NoneFromTheLastContourOfATubeToTheTubeBesideIt) {
  EXPECT_EQ(bridges_between(test::two_planar_tubes_side_by_side(), 1.3), 0u);
}

TEST(FindBridgeEdges, NoneOnAnEvenSurfaceSample) {
  test::SampleOptions options;
  options.point_count = 10000;
  const PointCloud cloud = test::sample_tube_surface(test::random_tree({}), options);
  const NeighborhoodGraph plain = build_neighborhood_graph(cloud, 0, 10, 24, 3.0, false);
  const NeighborhoodGraph bridged = build_neighborhood_graph(cloud, 0, 10, 24, 3.0, true);
  EXPECT_TRUE(bridged.contour_gap.empty());
  EXPECT_EQ(plain.targets, bridged.targets);
}

TEST(FindBridgeEdges, ExtractFollowsAPlanarScannedHelixAndCylinder) {
  for (const test::Centerline& truth :
       {test::cylinder(10.0, 1.0), test::helix(3.0, 4.0, 2.0, 0.6)}) {
    const PointCloud cloud = planar_scan_of(truth, 20000);
    const Result result = extract_skeleton(cloud, Params{});
    const test::SkeletonScore score = test::score_skeleton(result.skeleton, truth);
    EXPECT_LT(score.mean_distance_r, 0.15) << format_score(score);
    EXPECT_GT(score.coverage, 0.97) << format_score(score);
    EXPECT_EQ(score.branch_nodes, 0u) << format_score(score);
    EXPECT_EQ(score.endpoints, 2u) << format_score(score);
  }
}

}  // namespace
}  // namespace geoskel
