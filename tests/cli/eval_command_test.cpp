// `geoskel eval` as a user runs it: the metrics on stdout, one stderr line and exit 1 on a bad
// file, exit 2 on a bad command line.

#include "cli/cli_test_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

class EvalCommand : public geoskel::test::CliTest {
 protected:
  /// A straight chain along z from 0 to 10 with 11 nodes of radius `radius`, x offset `x`.
  static std::string chain_swc(double x, double radius) {
    std::ostringstream out;
    for (int i = 0; i <= 10; ++i) {
      out << i + 1 << " 0 " << x << " 0 " << i << " " << radius << " " << (i == 0 ? -1 : i) << "\n";
    }
    return out.str();
  }
};

TEST_F(EvalCommand, PrintsTheMetricsInTheReferencesRadii) {
  write("truth.swc", chain_swc(0.0, 2.0));
  write("skeleton.swc", chain_swc(1.0, 2.0));
  ASSERT_EQ(run("eval " + path("skeleton.swc") + " " + path("truth.swc")), 0) << stderr_;
  EXPECT_TRUE(stderr_.empty()) << stderr_;
  EXPECT_NE(stdout_.find("mean distance      0.500 r"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("coverage           100.000 %"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("endpoints          2 (reference 2)"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("radius error       0.000 %"), std::string::npos) << stdout_;
}

TEST_F(EvalCommand, JsonIsOneObject) {
  write("truth.swc", chain_swc(0.0, 2.0));
  write("skeleton.swc", chain_swc(1.0, 3.0));
  ASSERT_EQ(run("eval " + path("skeleton.swc") + " " + path("truth.swc") + " --json"), 0)
      << stderr_;
  EXPECT_EQ(stdout_.front(), '{') << stdout_;
  EXPECT_EQ(stdout_.substr(stdout_.size() - 2), "}\n") << stdout_;
  EXPECT_EQ(stdout_.find('\n'), stdout_.size() - 1) << stdout_;
  EXPECT_NE(stdout_.find("\"mean_distance\": 0.5,"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("\"radius_error\": 0.5}"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("\"unit\": \"r\""), std::string::npos) << stdout_;
}

TEST_F(EvalCommand, ReferenceWithoutRadiiTakesTheGivenRadius) {
  // OBJ polylines carry no radius: cloud units, unless --radius gives the scale.
  write("truth.obj", "v 0 0 0\nv 0 0 5\nv 0 0 10\nl 1 2 3\n");
  write("skeleton.swc", chain_swc(1.0, 2.0));
  ASSERT_EQ(run("eval " + path("skeleton.swc") + " " + path("truth.obj") + " --json"), 0)
      << stderr_;
  EXPECT_NE(stdout_.find("\"unit\": \"cloud\""), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("\"mean_distance\": 1,"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("\"radius_error\": null"), std::string::npos) << stdout_;
  ASSERT_EQ(run("eval " + path("skeleton.swc") + " " + path("truth.obj") + " --radius 4"), 0)
      << stderr_;
  EXPECT_NE(stdout_.find("mean distance      0.250 r"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("n/a"), std::string::npos) << stdout_;
}

TEST_F(EvalCommand, BadFilesFailWithOneLineNamingThem) {
  write("truth.swc", chain_swc(0.0, 1.0));
  write("broken.swc", "1 0 0 0 0 1 -1\n2 0 zero 0 1 1 1\n");
  for (const std::string& args :
       {path("absent.swc") + " " + path("truth.swc"), path("truth.swc") + " " + path("absent.obj"),
        path("broken.swc") + " " + path("truth.swc"), path("truth.swc") + " " + path("x.vrml")}) {
    const std::string named = args.find("absent.swc") != std::string::npos   ? "absent.swc"
                              : args.find("absent.obj") != std::string::npos ? "absent.obj"
                              : args.find("broken") != std::string::npos     ? "broken.swc"
                                                                             : "x.vrml";
    EXPECT_EQ(run("eval " + args), 1) << args << stderr_;
    EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
    EXPECT_NE(stderr_.find(named), std::string::npos) << stderr_;
    EXPECT_TRUE(stdout_.empty()) << stdout_;
  }
}

TEST_F(EvalCommand, UsageErrorsExitWithTwo) {
  write("truth.swc", chain_swc(0.0, 1.0));
  EXPECT_EQ(run("eval"), 2);
  EXPECT_EQ(run("eval " + path("truth.swc")), 2);
  EXPECT_EQ(run("eval " + path("truth.swc") + " " + path("truth.swc") + " --radius x"), 2);
  EXPECT_EQ(run("eval " + path("truth.swc") + " " + path("truth.swc") + " --radius -1"), 2);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find("radius"), std::string::npos) << stderr_;
  EXPECT_EQ(run("eval --help"), 0);
  EXPECT_NE(stdout_.find("--json"), std::string::npos) << stdout_;
}

}  // namespace
