// Params::keep_loops end to end: shapes whose branches merge again get one loop edge across the
// meeting, near the true axis; tree shapes get none, and the default adds none.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "geoskel/extract_skeleton.hpp"
#include "geoskel/find_loop_edges.hpp"
#include "geoskel/skeleton.hpp"
#include "geoskel/write.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kPoints = 12000;

PointCloud sampled(const test::Centerline& truth, bool cap_tips = true) {
  test::SampleOptions options;
  options.point_count = kPoints;
  options.cap_tips = cap_tips;
  return test::sample_tube_surface(truth, options);
}

Result extract(const PointCloud& cloud, bool keep_loops) {
  Params params;
  params.keep_loops = keep_loops;
  params.compute_fit = false;
  return extract_skeleton(cloud, params);
}

Vec3 midpoint(const Skeleton& skeleton, const std::pair<std::int32_t, std::int32_t>& edge) {
  return (skeleton.nodes[static_cast<std::size_t>(edge.first)].position +
          skeleton.nodes[static_cast<std::size_t>(edge.second)].position) *
         0.5;
}

double distance_to_ring(Vec3 p, double major_radius) {
  const double planar = std::hypot(p.x, p.y) - major_radius;
  return std::hypot(planar, p.z);
}

std::string describe_loops(const Skeleton& skeleton) {
  std::string out = std::to_string(skeleton.loop_edges.size()) + " loops";
  for (const auto& edge : skeleton.loop_edges) {
    const Vec3 a = skeleton.nodes[static_cast<std::size_t>(edge.first)].position;
    const Vec3 b = skeleton.nodes[static_cast<std::size_t>(edge.second)].position;
    char text[160];
    std::snprintf(text, sizeof text, "; %d (%.2f %.2f %.2f) - %d (%.2f %.2f %.2f)", edge.first, a.x,
                  a.y, a.z, edge.second, b.x, b.y, b.z);
    out += text;
  }
  return out;
}

TEST(FindLoopEdges, TorusGetsOneLoopOppositeTheSourceOnTheAxis) {
  const double major = 4.0;
  const PointCloud cloud = sampled(test::torus(major, 1.0), false);
  const Result result = extract(cloud, true);
  const Skeleton& skeleton = result.skeleton;
  SCOPED_TRACE(describe_loops(skeleton));
  ASSERT_EQ(count_loops(skeleton), 1u);
  const auto& edge = skeleton.loop_edges.front();
  EXPECT_LT(edge.first, edge.second);
  for (const std::int32_t end : {edge.first, edge.second}) {
    EXPECT_LT(distance_to_ring(skeleton.nodes[static_cast<std::size_t>(end)].position, major), 1.0);
  }
  const Vec3 middle = midpoint(skeleton, edge);
  const Vec3 source = cloud.points[result.components.front().source];
  const double turn =
      std::remainder(std::atan2(middle.y, middle.x) - std::atan2(source.y, source.x), 2.0 * kPi);
  EXPECT_GT(std::abs(turn), 0.75 * kPi);
}

TEST(FindLoopEdges, TubeThatSplitsAndRejoinsGetsOneLoopAtAJunction) {
  const double stem = 4.0;
  const double length = 10.0;
  const PointCloud cloud = sampled(test::eye(stem, 6.0, length, 1.0), false);
  const Result result = extract(cloud, true);
  const Skeleton& skeleton = result.skeleton;
  SCOPED_TRACE(describe_loops(skeleton));
  ASSERT_EQ(count_loops(skeleton), 1u);
  // The fronts split at one junction and meet at the other, the one away from the source.
  const Vec3 source = cloud.points[result.components.front().source];
  const Vec3 far_junction =
      source.z < stem + 0.5 * length ? Vec3{0, 0, stem + length} : Vec3{0, 0, stem};
  const Vec3 middle = midpoint(skeleton, skeleton.loop_edges.front());
  EXPECT_LT(distance(middle, far_junction), 3.0);
}

TEST(FindLoopEdges, DefaultAddsNoLoopEdges) {
  const PointCloud cloud = sampled(test::torus(4.0, 1.0), false);
  const Result plain = extract(cloud, false);
  EXPECT_TRUE(plain.skeleton.loop_edges.empty());
  const Result with_loops = extract(cloud, true);
  // The tree itself does not change: the loops are only added to it.
  ASSERT_EQ(with_loops.skeleton.size(), plain.skeleton.size());
  for (std::size_t i = 0; i < plain.skeleton.size(); ++i) {
    EXPECT_EQ(with_loops.skeleton.nodes[i].parent, plain.skeleton.nodes[i].parent);
    EXPECT_EQ(with_loops.skeleton.nodes[i].position, plain.skeleton.nodes[i].position);
  }
  EXPECT_EQ(with_loops.labels.node, plain.labels.node);
  // The reports name the option and the loops only when it is on.
  const std::string plain_json = format_skeleton(plain, "json");
  EXPECT_EQ(plain_json.find("loop"), std::string::npos);
  const std::string json = format_skeleton(with_loops, "json");
  EXPECT_NE(json.find("\"keep_loops\":true"), std::string::npos);
  EXPECT_NE(json.find("\"loop_count\":1,"), std::string::npos);
  EXPECT_EQ(format_skeleton(plain, "swc").find("loop"), std::string::npos);
  EXPECT_NE(format_skeleton(with_loops, "swc").find("\n# loop "), std::string::npos);
}

TEST(FindLoopEdges, TreeShapesGetNoLoops) {
  const struct {
    const char* name;
    test::Centerline truth;
  } shapes[] = {
      {"y", test::y_junction(6.0, 6.0, 35.0 * kPi / 180.0, 1.0)},
      {"t", test::t_junction(12.0, 6.0, 1.0)},
      {"u", test::u_shape(1.0, 1.0, 8.0)},
      {"random tree", test::random_tree({})},
  };
  for (const auto& shape : shapes) {
    SCOPED_TRACE(shape.name);
    const Result result = extract(sampled(shape.truth), true);
    EXPECT_EQ(count_loops(result.skeleton), 0u) << describe_loops(result.skeleton);
  }
}

}  // namespace
}  // namespace geoskel
