#include <gtest/gtest.h>

#include "geoskel/refine_skeleton.hpp"
#include "support/graph_from_edges.hpp"

namespace geoskel {
namespace {

// A trunk along x (nodes 0..3, branch node 3) splits into two chains a radius apart: A (nodes
// 4..7, a tip 4 units long) and B (nodes 8..17, running on). Every node owns five graph
// vertices, chained to each other and to the next node's.
struct Scene {
  Skeleton skeleton;
  std::vector<std::int32_t> vertex_node;
  std::vector<test::WeightedEdge> edges;
};

constexpr std::uint32_t kPerNode = 5;

std::uint32_t vertex(std::int32_t node, std::uint32_t k) {
  return static_cast<std::uint32_t>(node) * kPerNode + k;
}

void link(Scene& s, std::uint32_t a, std::uint32_t b, float length) {
  s.edges.push_back({a, b, length});
}

Scene two_chains(float edge_length, int last_b = 13) {
  Scene s;
  auto add = [&](double x, double y, std::int32_t parent) {
    s.skeleton.nodes.push_back({{x, y, 0.0}, 1.0, parent, 0, 0});
    return static_cast<std::int32_t>(s.skeleton.size() - 1);
  };
  std::int32_t at = -1;
  for (int i = 0; i <= 3; ++i) at = add(i, 0.0, at);
  const std::int32_t branch = at;
  at = branch;
  for (int i = 4; i <= 7; ++i) at = add(i, 0.5, at);
  at = branch;
  for (int i = 4; i <= last_b; ++i) at = add(i, -0.5, at);
  for (std::size_t n = 0; n < s.skeleton.size(); ++n) {
    const auto node = static_cast<std::int32_t>(n);
    for (std::uint32_t k = 0; k < kPerNode; ++k) s.vertex_node.push_back(node);
    for (std::uint32_t k = 0; k + 1 < kPerNode; ++k)
      link(s, vertex(node, k), vertex(node, k + 1), edge_length);
    const std::int32_t parent = s.skeleton.nodes[n].parent;
    if (parent >= 0) link(s, vertex(node, 0), vertex(parent, 0), edge_length);
  }
  return s;
}

/// The end of A (nodes 6, 7) lies against B's nodes at the same x (11, 12), as on either side
/// of a hole's far rim.
void touch_across(Scene& s, float edge_length) {
  for (const auto& [a, b] : {std::pair{6, 10}, std::pair{7, 11}}) {
    for (std::uint32_t k = 0; k < kPerNode; ++k) link(s, vertex(a, k), vertex(b, k), edge_length);
  }
}

NeighborhoodGraph graph_of(const Scene& s) {
  return test::graph_from_edges(s.vertex_node.size(), s.edges);
}

/// How many nodes drop_hole_tips removes from the scene.
std::size_t nodes_dropped(Scene& s) {
  const std::size_t before = s.skeleton.size();
  drop_hole_tips(s.skeleton, graph_of(s), s.vertex_node);
  return before - s.skeleton.size();
}

TEST(DropHoleTips, ATipWhoseEndTouchesTheOtherSideIsRemoved) {
  Scene s = two_chains(0.1F);
  touch_across(s, 0.1F);
  const std::size_t before = s.skeleton.size();
  const std::vector<std::int32_t> map = drop_hole_tips(s.skeleton, graph_of(s), s.vertex_node);
  ASSERT_EQ(s.skeleton.size(), before - 4);  // nodes 4..7
  EXPECT_EQ(map[7], 3);                      // A's points now belong to the branch node
  EXPECT_EQ(map[8], 4);
  for (std::size_t n = 1; n < s.skeleton.size(); ++n)
    EXPECT_EQ(s.skeleton.nodes[n].parent, static_cast<std::int32_t>(n) - 1);  // one chain
}

TEST(DropHoleTips, FreeTipsStay) {
  Scene s = two_chains(0.1F);
  EXPECT_EQ(nodes_dropped(s), 0u);
}

TEST(DropHoleTips, ATouchAlongTheBaseOrThroughLongEdgesSaysNothing) {
  // Edges half a radius long: a sparse scan, where edges jump between neighbouring twigs.
  Scene sparse = two_chains(0.5F);
  touch_across(sparse, 0.5F);
  EXPECT_EQ(nodes_dropped(sparse), 0u);
  // A touch at the base of the fork only (A's first node against B's first): twigs of one
  // fork, not a hole.
  Scene fork = two_chains(0.1F);
  for (std::uint32_t k = 0; k < kPerNode; ++k) link(fork, vertex(4, k), vertex(8, k), 0.1F);
  EXPECT_EQ(nodes_dropped(fork), 0u);
}

TEST(DropHoleTips, FrontsMeetingHeadOnStay) {
  // B ends where A's end touches it: two fronts of a loop (a torus cut open), not a hole.
  Scene s = two_chains(0.1F, 7);
  touch_across(s, 0.1F);
  EXPECT_EQ(nodes_dropped(s), 0u);
}

TEST(DropHoleTips, MismatchedLabelsChangeNothing) {
  Scene s = two_chains(0.1F);
  touch_across(s, 0.1F);
  const std::size_t before = s.skeleton.size();
  const std::vector<std::int32_t> map =
      drop_hole_tips(s.skeleton, graph_of(s), std::vector<std::int32_t>(3, 0));
  EXPECT_EQ(s.skeleton.size(), before);
  EXPECT_EQ(map[5], 5);
}

}  // namespace
}  // namespace geoskel
