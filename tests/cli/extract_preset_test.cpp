// --preset: a preset's settings land in the run, and the user's own options still win.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "cli/cli_test_fixture.hpp"
#include "geoskel/error.hpp"
#include "geoskel/params.hpp"
#include "geoskel/presets.hpp"
#include "support/synthetic_shapes.hpp"

namespace geoskel {
namespace {

class ExtractPreset : public test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    test::SampleOptions options;
    options.point_count = 3000;
    const PointCloud cloud = test::sample_tube_surface(test::cylinder(8.0, 1.0), options);
    std::ostringstream text;
    for (const Vec3& p : cloud.points) text << p.x << ' ' << p.y << ' ' << p.z << '\n';
    write("tube.xyz", text.str());
  }

  /// The JSON report's "params" text of a run with `options`, or "" when it failed.
  std::string params_of(const std::string& options) {
    if (run("extract " + path("tube.xyz") + " -o " + path("out.json") + " -q " + options) != 0)
      return "";
    const std::string json = slurp(path("out.json"));
    const std::size_t at = json.find("\"params\"");
    return at == std::string::npos ? "" : json.substr(at, json.find('}', at) - at);
  }
};

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(ExtractPreset, EachPresetSetsItsOptions) {
  const std::string tree = params_of("--preset tree");
  EXPECT_TRUE(has(tree, "\"source\":\"lowest-z\"")) << tree;
  EXPECT_TRUE(has(tree, "\"max_edge_ratio\":1.5")) << tree;
  EXPECT_TRUE(has(tree, "\"twig_neighbor_count\":5")) << tree;
  EXPECT_FALSE(has(params_of(""), "twig_neighbor_count"));  // off by default: bytes unchanged
  const std::string scan = params_of("--preset scan");
  EXPECT_TRUE(has(scan, "\"min_neighbor_count\":12")) << scan;
  EXPECT_TRUE(has(scan, "\"source\":\"auto\"")) << scan;
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("v.swc") + " --preset vessel"), 0)
      << stderr_;
  EXPECT_TRUE(has(stderr_, "loop")) << stderr_;  // --keep-loops: the summary counts them
}

TEST_F(ExtractPreset, ExplicitOptionsWinInAnyPosition) {
  for (const std::string& options :
       {std::string("--preset tree --max-edge-ratio 2 --source highest-z"),
        std::string("--max-edge-ratio 2 --source highest-z --preset tree")}) {
    const std::string params = params_of(options);
    EXPECT_TRUE(has(params, "\"max_edge_ratio\":2,")) << options << ": " << params;
    EXPECT_TRUE(has(params, "\"source\":\"highest-z\"")) << options << ": " << params;
  }
  const std::string scan = params_of("--min-neighbors 11 --preset scan");
  EXPECT_TRUE(has(scan, "\"min_neighbor_count\":11")) << scan;
}

TEST_F(ExtractPreset, UnknownPresetAndPaperTogetherAreUsageErrors) {
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("a.swc") + " --preset forest"), 2);
  EXPECT_TRUE(has(stderr_, "--preset")) << stderr_;
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("b.swc") + " --preset tree --paper"),
            2);
  EXPECT_FALSE(std::filesystem::exists(path("a.swc")));
  EXPECT_FALSE(std::filesystem::exists(path("b.swc")));
}

TEST(Presets, NamesRoundTripAndApplyOnlyTheirFields) {
  for (const std::string& name : preset_names()) {
    EXPECT_EQ(to_string(parse_preset(name)), name);
    EXPECT_FALSE(describe_preset(parse_preset(name)).empty()) << name;
    Params params;
    apply_preset(params, parse_preset(name));
    validate(params);
  }
  Params tree;
  tree.spur_length = 4.0;
  apply_preset(tree, Preset::kTree);
  EXPECT_EQ(tree.spur_length, 4.0);  // not the preset's to change
  EXPECT_EQ(tree.source.kind, SourceSpec::Kind::kExtreme);
  EXPECT_EQ(tree.source.axis, 2);
  EXPECT_FALSE(tree.source.highest);
  EXPECT_THROW(parse_preset("Tree"), Error);
}

}  // namespace
}  // namespace geoskel
