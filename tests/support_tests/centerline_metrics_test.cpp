// The test-side wrapper: a Centerline scored through the library, with its own input checks.

#include "support/centerline_metrics.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/synthetic_shapes.hpp"

namespace geoskel::test {
namespace {

TEST(CenterlineMetrics, ToSkeletonKeepsNodesRadiiAndParents) {
  const Centerline truth = y_junction(6, 6, 0.6, 1.5);
  const Skeleton skeleton = to_skeleton(truth);
  ASSERT_EQ(skeleton.size(), truth.nodes.size());
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    EXPECT_EQ(skeleton.nodes[i].position, truth.nodes[i].position);
    EXPECT_EQ(skeleton.nodes[i].radius, truth.nodes[i].radius);
    EXPECT_EQ(skeleton.nodes[i].parent, truth.nodes[i].parent);
  }
}

TEST(CenterlineMetrics, WrapperIsTheLibrary) {
  const Centerline truth = star(5, 6, 1);
  Skeleton shifted = to_skeleton(truth);
  for (auto& node : shifted.nodes) node.position += Vec3{0.3, 0, 0};
  EXPECT_EQ(format_score(score_skeleton(shifted, truth)),
            format_score(geoskel::score_skeleton(shifted, to_skeleton(truth))));
}

TEST(CenterlineMetrics, RejectsTruthsTheBuildersNeverMake) {
  EXPECT_THROW(score_skeleton(Skeleton{}, Centerline{}), std::invalid_argument);
  Centerline flat = cylinder(4, 1);
  flat.nodes[2].radius = 0.0;
  EXPECT_THROW(score_skeleton(to_skeleton(flat), flat), std::invalid_argument);
}

}  // namespace
}  // namespace geoskel::test
