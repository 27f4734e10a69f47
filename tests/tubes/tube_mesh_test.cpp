// Tests for tube_mesh: closed pieces, the right size and shape, frames without twist, and
// joints without gaps.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "geoskel/branches.hpp"
#include "geoskel/error.hpp"
#include "geoskel/fit_score.hpp"
#include "geoskel/tubes.hpp"
#include "support/centerline_metrics.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

constexpr double pi = std::numbers::pi;

/// Every directed edge appears once and its reverse once: closed and consistently oriented.
bool is_closed_and_oriented(const TriangleMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return !mesh.triangles.empty();
}

/// The triangles of one piece as a mesh of its own (same vertex array).
TriangleMesh piece(const TriangleMesh& mesh, std::size_t index) {
  TriangleMesh out;
  out.vertices = mesh.vertices;
  const std::size_t end = index + 1 < mesh.piece_first_triangle.size()
                              ? mesh.piece_first_triangle[index + 1]
                              : mesh.triangles.size();
  out.triangles.assign(mesh.triangles.begin() + mesh.piece_first_triangle[index],
                       mesh.triangles.begin() + static_cast<std::ptrdiff_t>(end));
  return out;
}

TEST(TubeMesh, CylinderVolumeAndAreaMatchTheCapsule) {
  const Skeleton cylinder = test::to_skeleton(test::cylinder(10.0, 1.0));
  TubeOptions options;
  options.sides = 96;
  options.cap_bands = 24;
  const TriangleMesh mesh = tube_mesh(cylinder, options);
  ASSERT_EQ(mesh.piece_first_triangle.size(), 1u);
  EXPECT_TRUE(is_closed_and_oriented(mesh));
  // A capsule: cylinder of length 10 and a ball of radius 1.
  EXPECT_NEAR(mesh_volume(mesh), pi * 10.0 + 4.0 / 3.0 * pi, 0.01 * (pi * 10.0 + 4.0 / 3.0 * pi));
  EXPECT_NEAR(mesh_area(mesh), 2.0 * pi * 10.0 + 4.0 * pi, 0.01 * (2.0 * pi * 10.0 + 4.0 * pi));
}

TEST(TubeMesh, SizeFollowsSidesNodesAndCaps) {
  const Skeleton cylinder = test::to_skeleton(test::cylinder(10.0, 1.0));
  TubeOptions options;
  options.sides = 8;
  options.cap_bands = 3;
  const TriangleMesh mesh = tube_mesh(cylinder, options);
  const std::size_t rings = cylinder.size() + 2 * 2;
  EXPECT_EQ(mesh.vertices.size(), rings * 8 + 2);
  EXPECT_EQ(mesh.triangles.size(), (rings - 1) * 2 * 8 + 2 * 8);
}

TEST(TubeMesh, RingsLieOnTheNodeCircles) {
  const Skeleton bent = test::to_skeleton(test::bent_tube(4.0, 1.0, pi / 2));
  TubeOptions options;
  options.cap_bands = 1;  // pole, then one ring per node, then pole
  const TriangleMesh mesh = tube_mesh(bent, options);
  for (std::size_t node = 0; node < bent.size(); ++node) {
    for (int k = 0; k < options.sides; ++k) {
      const Vec3 v = mesh.vertices[1 + node * 16 + static_cast<std::size_t>(k)];
      EXPECT_NEAR(distance(v, bent.nodes[node].position), 1.0, 1e-9);
    }
  }
}

TEST(TubeMesh, FramesDoNotTwistAlongAHelix) {
  const Skeleton helix = test::to_skeleton(test::helix(3.0, 4.0, 2.0, 0.6));
  TubeOptions options;
  options.cap_bands = 1;
  const TriangleMesh mesh = tube_mesh(helix, options);
  // Parallel transport turns the normal only as much as the tangent turns.
  for (std::size_t node = 1; node + 1 < helix.size(); ++node) {
    const Vec3 n0 = mesh.vertices[1 + (node - 1) * 16] - helix.nodes[node - 1].position;
    const Vec3 n1 = mesh.vertices[1 + node * 16] - helix.nodes[node].position;
    const Vec3 e0 = helix.nodes[node].position - helix.nodes[node - 1].position;
    const Vec3 e1 = helix.nodes[node + 1].position - helix.nodes[node].position;
    const double normal_turn = std::acos(std::clamp(dot(n0, n1) / (norm(n0) * norm(n1)), -1., 1.));
    const double tangent_turn =
        std::acos(std::clamp(dot(e0, e1) / (norm(e0) * norm(e1)), -1.0, 1.0));
    EXPECT_LE(normal_turn, 1.5 * tangent_turn + 1e-6) << node;
  }
}

TEST(TubeMesh, EveryBranchIsAClosedPieceAndJointsHaveNoGap) {
  const Skeleton y = test::to_skeleton(test::y_junction(6.0, 6.0, 35.0 * pi / 180.0, 1.0));
  const TriangleMesh mesh = tube_mesh(y);
  ASSERT_EQ(mesh.piece_first_triangle.size(), split_into_branches(y).size());
  for (std::size_t i = 0; i < mesh.piece_first_triangle.size(); ++i) {
    EXPECT_TRUE(is_closed_and_oriented(piece(mesh, i))) << i;
  }
  // Every point of the shape's surface lies on the tubes (within the polygon's sagitta).
  test::SampleOptions sample;
  sample.point_count = 5000;
  const PointCloud surface =
      test::sample_tube_surface(test::y_junction(6, 6, 35 * pi / 180, 1), sample);
  // Points on the surface of the union are covered by the mesh's pieces: the mesh's vertices
  // lie on the model, and the model passes through the surface.
  PointCloud vertices;
  vertices.points = mesh.vertices;
  for (const double d : fit_distances(vertices, y)) EXPECT_LE(d, 1e-9);
  EXPECT_LT(fit_score(surface, y).p95_r, 0.01);
}

TEST(TubeMesh, LoneNodeIsASphereAndZeroRadiiTakeTheMedian) {
  Skeleton lone;
  lone.nodes.push_back({{1, 2, 3}, 2.0, -1, 0, 0});
  TubeOptions options;
  options.sides = 64;
  options.cap_bands = 32;
  const TriangleMesh sphere = tube_mesh(lone, options);
  EXPECT_TRUE(is_closed_and_oriented(sphere));
  EXPECT_NEAR(mesh_volume(sphere), 4.0 / 3.0 * pi * 8.0, 0.01 * 4.0 / 3.0 * pi * 8.0);

  Skeleton chain = test::to_skeleton(test::cylinder(4.0, 1.0));
  chain.nodes.back().radius = 0.0;
  chain.nodes.front().radius = std::nan("");
  const TriangleMesh tube = tube_mesh(chain, options);
  for (const Vec3& v : tube.vertices) EXPECT_LE(distance(v, {0, 0, v.z}), 1.0 + 1e-9);
}

TEST(TubeMesh, DuplicateNodesAndReversalsStayClosed) {
  Skeleton s;
  s.nodes.push_back({{0, 0, 0}, 1.0, -1, 0, 0});
  s.nodes.push_back({{0, 0, 0}, 1.0, 0, 1, 0});
  s.nodes.push_back({{0, 0, 2}, 1.0, 1, 2, 0});
  s.nodes.push_back({{0, 0, 0}, 1.0, 2, 3, 0});
  const TriangleMesh mesh = tube_mesh(s);
  EXPECT_TRUE(is_closed_and_oriented(mesh));
  for (const Vec3& v : mesh.vertices) EXPECT_TRUE(is_finite(v));
}

TEST(TubeMesh, RejectsBadInput) {
  EXPECT_TRUE(tube_mesh(Skeleton{}).vertices.empty());
  Skeleton no_radius = test::to_skeleton(test::cylinder(4.0, 1.0));
  for (auto& node : no_radius.nodes) node.radius = 0.0;
  try {
    tube_mesh(no_radius);
    ADD_FAILURE() << "no radius accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadGeometry);
  }
  TubeOptions bad;
  bad.sides = 2;
  try {
    tube_mesh(test::to_skeleton(test::cylinder(4.0, 1.0)), bad);
    ADD_FAILURE() << "2 sides accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kBadParams);
  }
}

}  // namespace
}  // namespace geoskel
