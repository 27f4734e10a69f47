#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_runs.hpp"

namespace geoskel {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A tube of radius 1 along z from z = 0 to z = 10, sampled on rings 0.05 apart (every 10
// degrees), with a hemispherical cap on either end or open there, and a skeleton of nodes on
// its axis from z = `from` to z = `to`, 0.25 apart. Each point belongs to the node nearest
// along z, the end nodes taking the points beyond them (a cap's trimmed rings).
struct Tube {
  PointCloud cloud;
  Skeleton skeleton;
  std::vector<std::int32_t> vertex_node;
};

/// A ring of points every 10 degrees, those that `keep` keeps.
template <class Keep>
void add_ring(PointCloud& cloud, double z, double radius, Keep keep) {
  for (int a = 0; a < 36; ++a) {
    const double angle = 2.0 * kPi * a / 36.0;
    const Vec3 p{radius * std::cos(angle), radius * std::sin(angle), z};
    if (keep(p)) cloud.points.push_back(p);
  }
}

void add_ring(PointCloud& cloud, double z, double radius) {
  add_ring(cloud, z, radius, [](const Vec3&) { return true; });
}

/// `top_slant` > 0 cuts an open top at a slant instead: the rim at z = 10 + top_slant x.
Tube capped_tube(bool cap_top, bool cap_bottom, double from, double to, bool root_at_top,
                 double top_slant = 0.0) {
  Tube t;
  const auto below_rim = [top_slant](const Vec3& p) {
    return p.z <= 10.0 + 1e-9 + top_slant * p.x;
  };
  for (int k = 0; k <= 240; ++k) add_ring(t.cloud, 0.05 * k, 1.0, below_rim);
  // A hemisphere's area is uniform in height: rings evenly spaced in height.
  for (int k = 1; k <= 20; ++k) {
    const double h = 0.05 * k;
    const double radius = std::sqrt(std::max(0.0, 1.0 - h * h));
    if (cap_top) add_ring(t.cloud, 10.0 + h, radius);
    if (cap_bottom) add_ring(t.cloud, -h, radius);
  }
  const int count = static_cast<int>(std::lround((to - from) / 0.25)) + 1;
  for (int i = 0; i < count; ++i) {
    const double z = root_at_top ? to - 0.25 * i : from + 0.25 * i;
    t.skeleton.nodes.push_back({{0, 0, z}, 1.0, i - 1, i, 0});
  }
  for (const Vec3& p : t.cloud.points) {
    const double z = std::clamp(p.z, from, to);
    const auto step = static_cast<std::int32_t>(std::lround((z - from) / 0.25));
    t.vertex_node.push_back(root_at_top ? count - 1 - step : step);
  }
  return t;
}

std::vector<std::size_t> tips(const Skeleton& s) {
  const std::vector<std::uint32_t> children = child_counts(s);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (detail::is_curve_end(s, i, children[i])) out.push_back(i);
  }
  return out;
}

void expect_parents_first(const Skeleton& s) {
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_LT(s.nodes[i].parent, static_cast<int>(i));
}

TEST(ExtendTips, ClosedTipReachesTheCentreOfItsCap) {
  Tube t = capped_tube(true, false, 0.0, 8.0, false);
  const std::size_t before = t.skeleton.size();
  const std::vector<std::int32_t> map = extend_tips(t.skeleton, t.cloud, t.vertex_node);
  ASSERT_EQ(t.skeleton.size(), before + 1);
  ASSERT_EQ(map.size(), before + 1);
  expect_parents_first(t.skeleton);
  // The new node is the leaf, on the axis at the cap's centre; it hangs from the old tip.
  const SkeletonNode& end = t.skeleton.nodes.back();
  EXPECT_NEAR(end.position.z, 10.0, 0.1);
  EXPECT_NEAR(std::hypot(end.position.x, end.position.y), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(end.radius, 1.0);
  EXPECT_EQ(end.parent, map[before - 1]);
  // The bottom end, at the open rim, stays where it was.
  EXPECT_DOUBLE_EQ(t.skeleton.nodes[0].position.z, 0.0);
}

TEST(ExtendTips, OpenEndsStay) {
  // The chain stops two radii short of either open end, or of a rim cut at 45 degrees: open
  // ends are left as they are.
  for (const double slant : {0.0, 1.0}) {
    Tube t = capped_tube(false, false, 2.0, 8.0, false, slant);
    const Skeleton before = t.skeleton;
    extend_tips(t.skeleton, t.cloud, t.vertex_node);
    ASSERT_EQ(t.skeleton.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i)
      EXPECT_EQ(t.skeleton.nodes[i].position, before.nodes[i].position);
  }
}

TEST(ExtendTips, ARootEndGetsANewRootBeforeIt) {
  // The root at the top (z = 8, the source's end), the chain running down to z = 2; both ends
  // closed.
  Tube t = capped_tube(true, true, 2.0, 8.0, true);
  const std::size_t before = t.skeleton.size();
  const std::vector<std::int32_t> map = extend_tips(t.skeleton, t.cloud, t.vertex_node);
  ASSERT_EQ(t.skeleton.size(), before + 2);
  expect_parents_first(t.skeleton);
  // The old nodes keep their places under the map.
  for (std::size_t i = 0; i < before; ++i) {
    EXPECT_DOUBLE_EQ(t.skeleton.nodes[static_cast<std::size_t>(map[i])].position.z,
                     8.0 - 0.25 * static_cast<double>(i));
  }
  const std::vector<std::size_t> ends = tips(t.skeleton);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(t.skeleton.nodes[ends[0]].parent, -1);
  EXPECT_NEAR(t.skeleton.nodes[ends[0]].position.z, 10.0, 0.1);
  EXPECT_NEAR(t.skeleton.nodes[ends[1]].position.z, 0.0, 0.1);
}

TEST(ExtendTips, ATipAtItsCapsCentreOrWithoutPointsStays) {
  Tube at_centre = capped_tube(true, false, 0.0, 10.0, false);
  const std::size_t count = at_centre.skeleton.size();
  extend_tips(at_centre.skeleton, at_centre.cloud, at_centre.vertex_node);
  EXPECT_EQ(at_centre.skeleton.size(), count);

  Tube unlabelled = capped_tube(true, false, 0.0, 8.0, false);
  for (std::int32_t& node : unlabelled.vertex_node) node = -1;
  extend_tips(unlabelled.skeleton, unlabelled.cloud, unlabelled.vertex_node);
  EXPECT_EQ(unlabelled.skeleton.size(), count - 8);  // the chain from 2 to 8, not to 10
  Skeleton empty;
  EXPECT_TRUE(extend_tips(empty, unlabelled.cloud, {}).empty());
}

}  // namespace
}  // namespace geoskel
