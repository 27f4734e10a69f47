// Tests for the SWC writer: the exact text of a small skeleton.
#include <gtest/gtest.h>

#include "geoskel/version.hpp"
#include "geoskel/write.hpp"
#include "write/write_test_util.hpp"

namespace geoskel {
namespace {

TEST(WriteSwc, ExactTextOfAChain) {
  const test::TempDir dir;
  write_skeleton(test::chain_skeleton(), dir.file("s.swc"));
  EXPECT_EQ(test::read_bytes(dir.file("s.swc")), std::string("# geoskel ") + kVersion +
                                                     " skeletal curves (Verroust & Lazarus 1999)\n"
                                                     "# id type x y z radius parent\n"
                                                     "1 0 0 0 0 1 -1\n"
                                                     "2 0 1 0.5 -2 0.25 1\n"
                                                     "3 0 1.5 1e-07 3 0.1 2\n");
}

TEST(WriteSwc, HeaderRecordsTheParameters) {
  const test::TempDir dir;
  write_skeleton(test::sample_result(), dir.file("s.swc"));
  const std::string text = test::read_bytes(dir.file("s.swc"));
  EXPECT_NE(text.find("\n# params neighbor_count=8 min_neighbor_count=6 max_neighbor_count=20 "
                      "level_count=40 alpha=0.05 beta=0.9 source=lowest-z sections=paper "
                      "cut_factor=1.25 spur_length=3 cap_radius_ratio=0.85 "
                      "place_branch_nodes=true drop_hole_tips=true extend_tips=true "
                      "fit_circles=true smooth_spacing=0 max_edge_ratio=3 "
                      "bridge_contours=true outlier_ratio=3 "
                      "outlier_global_ratio=20 min_component_points=0\n"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace geoskel
