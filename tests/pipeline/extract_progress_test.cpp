// Progress reports of extract_skeleton: every stage once, in pipeline order, fractions
// non-decreasing in [0, 1] and ending at ("done", 1); the result does not change.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "geoskel/extract_skeleton.hpp"
#include "geoskel/write.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

struct Report {
  std::string stage;
  double fraction;
};

TEST(ExtractProgress, StagesInOrderWithMonotoneFractions) {
  test::SampleOptions sampling;
  sampling.point_count = 5000;
  const test::SyntheticShape shape =
      test::make_synthetic_shape("cylinder", test::cylinder(8.0, 1.0), sampling);
  std::vector<Report> reports;
  RunOptions run;
  run.progress = [&reports](std::string_view stage, double fraction) {
    reports.push_back({std::string(stage), fraction});
  };
  const Result with = extract_skeleton(shape.cloud, Params{}, run);

  std::vector<std::string> stages;
  for (const Report& report : reports) stages.push_back(report.stage);
  EXPECT_EQ(stages,
            (std::vector<std::string>{"neighborhood", "source", "geodesic", "levels", "sections",
                                      "link", "refine", "labels", "fit", "done"}));
  double last = 0.0;
  for (const Report& report : reports) {
    EXPECT_GE(report.fraction, last) << report.stage;
    EXPECT_LE(report.fraction, 1.0) << report.stage;
    last = report.fraction;
  }
  EXPECT_EQ(reports.front().fraction, 0.0);
  EXPECT_EQ(reports.back().fraction, 1.0);

  const Result without = extract_skeleton(shape.cloud, Params{});
  EXPECT_EQ(format_skeleton(with, "swc"), format_skeleton(without, "swc"));
}

TEST(ExtractProgress, NoFitStageWhenTheFitIsOff) {
  test::SampleOptions sampling;
  sampling.point_count = 3000;
  const test::SyntheticShape shape =
      test::make_synthetic_shape("cylinder", test::cylinder(8.0, 1.0), sampling);
  std::vector<std::string> stages;
  RunOptions run;
  run.progress = [&stages](std::string_view stage, double) { stages.emplace_back(stage); };
  Params params;
  params.compute_fit = false;
  extract_skeleton(shape.cloud, params, run);
  ASSERT_GE(stages.size(), 2u);
  EXPECT_EQ(stages[stages.size() - 2], "labels");
  EXPECT_EQ(stages.back(), "done");
}

}  // namespace
}  // namespace geoskel
